<?xml version="1.0" encoding="UTF-8"?>

<!-- town03_like.net.xml: built by harness.sumo.netbuild from networks/src/town03_like/ with netconvert 1.28.0, options: offset.disable-normalization sidewalks.guess default.sidewalk-width=2.0 crossings.guess no-turnarounds default.junctions.radius=8 tls.default-type=static junctions.corner-detail=5 output.original-names=false xml-validation=never -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="50.00,50.00,450.00,450.00" origBoundary="50.00,50.00,450.00,450.00" projParameter="!"/>

    <edge id=":je_0" function="internal">
        <lane id=":je_0_0" index="0" disallow="pedestrian" speed="13.89" length="30.59" width="3.50" shape="451.12,234.70 451.12,265.30"/>
    </edge>
    <edge id=":je_1" function="internal">
        <lane id=":je_1_0" index="0" disallow="pedestrian" speed="10.24" length="8.10" width="3.50" shape="451.12,234.70 450.57,242.16 450.32,242.73"/>
    </edge>
    <edge id=":je_6" function="internal">
        <lane id=":je_6_0" index="0" disallow="pedestrian" speed="10.24" length="16.48" width="3.50" shape="450.32,242.73 448.22,247.49 444.07,250.68 438.12,251.75"/>
    </edge>
    <edge id=":je_2" function="internal">
        <lane id=":je_2_0" index="0" disallow="pedestrian" speed="8.32" length="11.76" width="3.50" shape="438.12,244.75 442.43,244.13 445.45,242.27 447.18,239.18 447.21,238.87"/>
    </edge>
    <edge id=":je_3" function="internal">
        <lane id=":je_3_0" index="0" disallow="pedestrian" speed="10.24" length="20.56" width="3.50" shape="438.12,248.25 444.07,249.32 448.22,252.51 450.57,257.84 450.82,261.28"/>
    </edge>
    <edge id=":je_7" function="internal">
        <lane id=":je_7_0" index="0" disallow="pedestrian" speed="8.32" length="4.04" width="3.50" shape="447.21,238.87 447.62,234.85"/>
    </edge>
    <edge id=":je_8" function="internal">
        <lane id=":je_8_0" index="0" disallow="pedestrian" speed="10.24" length="4.03" width="3.50" shape="450.82,261.28 451.12,265.30"/>
    </edge>
    <edge id=":je_4" function="internal">
        <lane id=":je_4_0" index="0" disallow="pedestrian" speed="8.32" length="11.76" width="3.50" shape="447.62,265.15 447.18,260.82 445.45,257.73 442.43,255.87 442.12,255.82"/>
    </edge>
    <edge id=":je_5" function="internal">
        <lane id=":je_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.30" width="3.50" shape="447.62,265.15 447.62,234.85"/>
    </edge>
    <edge id=":je_9" function="internal">
        <lane id=":je_9_0" index="0" disallow="pedestrian" speed="8.32" length="4.04" width="3.50" shape="442.12,255.82 438.12,255.25"/>
    </edge>
    <edge id=":je_c0" function="crossing" crossingEdges="je_mse mse_je">
        <lane id=":je_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="445.95,236.92 452.95,236.63" outlineShape="445.87,234.92 452.86,234.63 452.96,234.63 452.86,234.63 453.03,238.63 445.29,238.95 445.75,237.39"/>
    </edge>
    <edge id=":je_c1" function="crossing" crossingEdges="je_re re_je">
        <lane id=":je_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="440.12,257.00 440.12,243.00" outlineShape="438.12,257.00 438.12,242.90 440.58,242.78 442.12,242.26 442.12,257.74 440.58,257.22"/>
    </edge>
    <edge id=":je_c2" function="crossing" crossingEdges="je_mne mne_je">
        <lane id=":je_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="452.95,263.37 445.95,263.08" outlineShape="452.86,265.37 445.87,265.08 445.77,265.07 445.87,265.08 445.75,262.61 445.29,261.05 453.03,261.37 452.96,265.37 454.86,265.45 454.86,234.55 452.86,234.63 453.03,238.63 453.03,261.37"/>
    </edge>
    <edge id=":je_w0" function="walkingarea">
        <lane id=":je_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.94" width="4.00" shape="453.03,261.37 452.86,265.37 454.86,265.45 454.86,234.55 452.86,234.63 453.03,238.63"/>
    </edge>
    <edge id=":je_w1" function="walkingarea">
        <lane id=":je_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.89" width="4.00" shape="445.87,234.92 443.87,235.01 438.12,241.00 438.12,243.00 440.58,242.78 442.58,242.10 444.10,240.98 445.16,239.41 445.75,237.39"/>
    </edge>
    <edge id=":je_w2" function="walkingarea">
        <lane id=":je_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.89" width="4.00" shape="438.12,257.00 438.12,259.00 443.87,264.99 445.87,265.08 445.75,262.61 445.16,260.59 444.10,259.02 442.58,257.90 440.58,257.22"/>
    </edge>
    <edge id=":jn_0" function="internal">
        <lane id=":jn_0_0" index="0" disallow="pedestrian" speed="13.89" length="30.59" width="3.50" shape="265.29,451.12 234.71,451.12"/>
    </edge>
    <edge id=":jn_1" function="internal">
        <lane id=":jn_1_0" index="0" disallow="pedestrian" speed="10.24" length="8.10" width="3.50" shape="265.29,451.12 257.84,450.57 257.27,450.32"/>
    </edge>
    <edge id=":jn_6" function="internal">
        <lane id=":jn_6_0" index="0" disallow="pedestrian" speed="10.24" length="16.48" width="3.50" shape="257.27,450.32 252.51,448.22 249.32,444.07 248.25,438.12"/>
    </edge>
    <edge id=":jn_2" function="internal">
        <lane id=":jn_2_0" index="0" disallow="pedestrian" speed="8.32" length="15.80" width="3.50" shape="255.25,438.12 255.87,442.43 257.72,445.45 260.82,447.18 265.15,447.62"/>
    </edge>
    <edge id=":jn_3" function="internal">
        <lane id=":jn_3_0" index="0" disallow="pedestrian" speed="10.24" length="24.58" width="3.50" shape="251.75,438.12 250.68,444.07 247.49,448.22 242.16,450.57 234.71,451.12"/>
    </edge>
    <edge id=":jn_4" function="internal">
        <lane id=":jn_4_0" index="0" disallow="pedestrian" speed="8.32" length="11.75" width="3.50" shape="234.85,447.62 239.18,447.18 242.28,445.45 244.13,442.43 244.18,442.12"/>
    </edge>
    <edge id=":jn_5" function="internal">
        <lane id=":jn_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.30" width="3.50" shape="234.85,447.62 265.15,447.62"/>
    </edge>
    <edge id=":jn_7" function="internal">
        <lane id=":jn_7_0" index="0" disallow="pedestrian" speed="8.32" length="4.04" width="3.50" shape="244.18,442.12 244.75,438.12"/>
    </edge>
    <edge id=":jn_c0" function="crossing" crossingEdges="jn_mne mne_jn">
        <lane id=":jn_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="263.08,445.96 263.37,452.95" outlineShape="265.08,445.87 265.37,452.87 261.37,453.03 261.05,445.30 262.61,445.75"/>
    </edge>
    <edge id=":jn_c1" function="crossing" crossingEdges="jn_xn xn_jn">
        <lane id=":jn_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="243.00,440.12 257.00,440.12" outlineShape="242.90,438.12 257.00,438.12 257.22,440.58 257.74,442.12 242.26,442.12 242.78,440.58"/>
    </edge>
    <edge id=":jn_c2" function="crossing" crossingEdges="jn_mnw mnw_jn">
        <lane id=":jn_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.01" width="4.00" shape="236.63,452.95 236.92,445.95" outlineShape="234.63,452.87 234.92,445.86 234.93,445.76 234.92,445.87 237.39,445.75 238.95,445.30 238.63,453.03 234.63,452.87 234.55,454.87 265.45,454.87 265.37,452.87 261.37,453.03 238.63,453.03"/>
    </edge>
    <edge id=":jn_w0" function="walkingarea">
        <lane id=":jn_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.93" width="4.00" shape="238.63,453.03 234.63,452.87 234.55,454.87 265.45,454.87 265.37,452.87 261.37,453.03"/>
    </edge>
    <edge id=":jn_w1" function="walkingarea">
        <lane id=":jn_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.89" width="4.00" shape="265.08,445.87 264.99,443.88 259.00,438.12 257.00,438.12 257.22,440.58 257.90,442.58 259.02,444.10 260.59,445.16 262.61,445.75"/>
    </edge>
    <edge id=":jn_w2" function="walkingarea">
        <lane id=":jn_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.88" width="4.00" shape="243.00,438.12 241.00,438.12 235.01,443.88 234.92,445.87 237.39,445.75 239.41,445.16 240.98,444.10 242.10,442.58 242.78,440.58"/>
    </edge>
    <edge id=":js_0" function="internal">
        <lane id=":js_0_0" index="0" disallow="pedestrian" speed="8.32" length="11.75" width="3.50" shape="244.75,61.88 244.13,57.57 242.28,54.55 239.18,52.82 238.87,52.79"/>
    </edge>
    <edge id=":js_1" function="internal">
        <lane id=":js_1_0" index="0" disallow="pedestrian" speed="10.24" length="20.55" width="3.50" shape="248.25,61.88 249.32,55.93 252.51,51.78 257.84,49.43 261.28,49.18"/>
    </edge>
    <edge id=":js_6" function="internal">
        <lane id=":js_6_0" index="0" disallow="pedestrian" speed="8.32" length="4.04" width="3.50" shape="238.87,52.79 234.85,52.38"/>
    </edge>
    <edge id=":js_7" function="internal">
        <lane id=":js_7_0" index="0" disallow="pedestrian" speed="10.24" length="4.03" width="3.50" shape="261.28,49.18 265.29,48.88"/>
    </edge>
    <edge id=":js_2" function="internal">
        <lane id=":js_2_0" index="0" disallow="pedestrian" speed="8.32" length="11.75" width="3.50" shape="265.15,52.38 260.82,52.82 257.72,54.55 255.87,57.57 255.82,57.88"/>
    </edge>
    <edge id=":js_3" function="internal">
        <lane id=":js_3_0" index="0" disallow="pedestrian" speed="13.89" length="30.30" width="3.50" shape="265.15,52.38 234.85,52.38"/>
    </edge>
    <edge id=":js_8" function="internal">
        <lane id=":js_8_0" index="0" disallow="pedestrian" speed="8.32" length="4.04" width="3.50" shape="255.82,57.88 255.25,61.88"/>
    </edge>
    <edge id=":js_4" function="internal">
        <lane id=":js_4_0" index="0" disallow="pedestrian" speed="13.89" length="30.59" width="3.50" shape="234.71,48.88 265.29,48.88"/>
    </edge>
    <edge id=":js_5" function="internal">
        <lane id=":js_5_0" index="0" disallow="pedestrian" speed="10.24" length="8.10" width="3.50" shape="234.71,48.88 242.16,49.43 242.73,49.68"/>
    </edge>
    <edge id=":js_9" function="internal">
        <lane id=":js_9_0" index="0" disallow="pedestrian" speed="10.24" length="16.48" width="3.50" shape="242.73,49.68 247.49,51.78 250.68,55.93 251.75,61.88"/>
    </edge>
    <edge id=":js_c0" function="crossing" crossingEdges="js_xs xs_js">
        <lane id=":js_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="257.00,59.88 243.00,59.88" outlineShape="257.00,61.88 242.90,61.88 242.78,59.42 242.26,57.88 257.74,57.88 257.22,59.42"/>
    </edge>
    <edge id=":js_c1" function="crossing" crossingEdges="js_mse mse_js">
        <lane id=":js_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.01" width="4.00" shape="263.37,47.05 263.08,54.05" outlineShape="265.37,47.13 265.08,54.14 265.07,54.24 265.08,54.13 262.61,54.25 261.05,54.70 261.37,46.97 265.37,47.13 265.45,45.13 234.55,45.13 234.63,47.13 238.63,46.97 261.37,46.97"/>
    </edge>
    <edge id=":js_c2" function="crossing" crossingEdges="js_msw msw_js">
        <lane id=":js_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="236.92,54.04 236.63,47.05" outlineShape="234.92,54.13 234.63,47.13 238.63,46.97 238.95,54.70 237.39,54.25"/>
    </edge>
    <edge id=":js_w0" function="walkingarea">
        <lane id=":js_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.89" width="4.00" shape="234.92,54.13 235.01,56.12 241.00,61.88 243.00,61.88 242.78,59.42 242.10,57.42 240.98,55.90 239.41,54.84 237.39,54.25"/>
    </edge>
    <edge id=":js_w1" function="walkingarea">
        <lane id=":js_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.88" width="4.00" shape="257.00,61.88 259.00,61.88 264.99,56.12 265.08,54.13 262.61,54.25 260.59,54.84 259.02,55.90 257.90,57.42 257.22,59.42"/>
    </edge>
    <edge id=":js_w2" function="walkingarea">
        <lane id=":js_w2_0" index="0" allow="pedestrian" speed="2.78" length="19.93" width="4.00" shape="261.37,46.97 265.37,47.13 265.45,45.13 234.55,45.13 234.63,47.13 238.63,46.97"/>
    </edge>
    <edge id=":jw_0" function="internal">
        <lane id=":jw_0_0" index="0" disallow="pedestrian" speed="13.89" length="30.59" width="3.50" shape="48.88,265.30 48.88,234.70"/>
    </edge>
    <edge id=":jw_1" function="internal">
        <lane id=":jw_1_0" index="0" disallow="pedestrian" speed="10.24" length="8.10" width="3.50" shape="48.88,265.30 49.43,257.84 49.68,257.27"/>
    </edge>
    <edge id=":jw_6" function="internal">
        <lane id=":jw_6_0" index="0" disallow="pedestrian" speed="10.24" length="16.48" width="3.50" shape="49.68,257.27 51.78,252.51 55.93,249.32 61.88,248.25"/>
    </edge>
    <edge id=":jw_2" function="internal">
        <lane id=":jw_2_0" index="0" disallow="pedestrian" speed="8.32" length="11.76" width="3.50" shape="61.88,255.25 57.57,255.87 54.55,257.73 52.82,260.82 52.79,261.13"/>
    </edge>
    <edge id=":jw_3" function="internal">
        <lane id=":jw_3_0" index="0" disallow="pedestrian" speed="10.24" length="20.56" width="3.50" shape="61.88,251.75 55.93,250.68 51.78,247.49 49.43,242.16 49.18,238.72"/>
    </edge>
    <edge id=":jw_7" function="internal">
        <lane id=":jw_7_0" index="0" disallow="pedestrian" speed="8.32" length="4.04" width="3.50" shape="52.79,261.13 52.38,265.15"/>
    </edge>
    <edge id=":jw_8" function="internal">
        <lane id=":jw_8_0" index="0" disallow="pedestrian" speed="10.24" length="4.03" width="3.50" shape="49.18,238.72 48.88,234.70"/>
    </edge>
    <edge id=":jw_4" function="internal">
        <lane id=":jw_4_0" index="0" disallow="pedestrian" speed="8.32" length="11.76" width="3.50" shape="52.38,234.85 52.82,239.18 54.55,242.27 57.57,244.13 57.88,244.18"/>
    </edge>
    <edge id=":jw_5" function="internal">
        <lane id=":jw_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.30" width="3.50" shape="52.38,234.85 52.38,265.15"/>
    </edge>
    <edge id=":jw_9" function="internal">
        <lane id=":jw_9_0" index="0" disallow="pedestrian" speed="8.32" length="4.04" width="3.50" shape="57.88,244.18 61.88,244.75"/>
    </edge>
    <edge id=":jw_c0" function="crossing" crossingEdges="jw_mnw mnw_jw">
        <lane id=":jw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="54.05,263.08 47.05,263.37" outlineShape="54.13,265.08 47.14,265.37 46.97,261.37 54.71,261.05 54.25,262.61"/>
    </edge>
    <edge id=":jw_c1" function="crossing" crossingEdges="jw_rw rw_jw">
        <lane id=":jw_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="59.88,243.00 59.88,257.00" outlineShape="61.88,242.90 61.88,257.00 59.42,257.22 57.88,257.74 57.88,242.26 59.42,242.78"/>
    </edge>
    <edge id=":jw_c2" function="crossing" crossingEdges="jw_msw msw_jw">
        <lane id=":jw_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="47.05,236.63 54.05,236.92" outlineShape="47.14,234.63 54.13,234.92 54.25,237.39 54.71,238.95 46.97,238.63 47.04,234.63 45.14,234.55 45.14,265.45 47.14,265.37 46.97,261.37 46.97,238.63"/>
    </edge>
    <edge id=":jw_w0" function="walkingarea">
        <lane id=":jw_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.94" width="4.00" shape="46.97,238.63 47.14,234.63 45.14,234.55 45.14,265.45 47.14,265.37 46.97,261.37"/>
    </edge>
    <edge id=":jw_w1" function="walkingarea">
        <lane id=":jw_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.89" width="4.00" shape="54.13,265.08 56.13,264.99 61.88,259.00 61.88,257.00 59.42,257.22 57.42,257.90 55.90,259.02 54.84,260.59 54.25,262.61"/>
    </edge>
    <edge id=":jw_w2" function="walkingarea">
        <lane id=":jw_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.89" width="4.00" shape="61.88,243.00 61.88,241.00 56.13,235.01 54.13,234.92 54.25,237.39 54.84,239.41 55.90,240.98 57.42,242.10 59.42,242.78"/>
    </edge>
    <edge id=":mne_0" function="internal">
        <lane id=":mne_0_0" index="0" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="423.22,353.09 419.69,359.00 416.45,364.20 412.96,369.23 408.68,374.59"/>
    </edge>
    <edge id=":mne_1" function="internal">
        <lane id=":mne_1_0" index="0" disallow="pedestrian" speed="13.70" length="4.59" width="3.50" shape="423.22,353.09 420.17,356.51"/>
    </edge>
    <edge id=":mne_6" function="internal">
        <lane id=":mne_6_0" index="0" disallow="pedestrian" speed="13.70" length="20.94" width="3.50" shape="420.17,356.51 419.84,356.88 414.89,359.59 408.38,361.21 400.30,361.75"/>
    </edge>
    <edge id=":mne_2" function="internal">
        <lane id=":mne_2_0" index="0" disallow="pedestrian" speed="12.73" length="21.94" width="3.50" shape="400.30,358.25 407.45,357.81 413.15,356.51 417.41,354.33 420.22,351.29"/>
    </edge>
    <edge id=":mne_3" function="internal">
        <lane id=":mne_3_0" index="0" disallow="pedestrian" speed="8.39" length="24.02" width="3.50" shape="400.30,358.25 406.85,359.71 410.80,363.51 411.60,368.77 408.68,374.59"/>
    </edge>
    <edge id=":mne_4" function="internal">
        <lane id=":mne_4_0" index="0" disallow="pedestrian" speed="7.43" length="14.43" width="3.50" shape="405.82,372.54 408.93,367.82 409.05,364.45 406.17,362.42 404.30,362.21"/>
    </edge>
    <edge id=":mne_5" function="internal">
        <lane id=":mne_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.71" width="3.50" shape="405.82,372.54 410.09,367.22 413.53,362.28 416.71,357.16 420.22,351.29"/>
    </edge>
    <edge id=":mne_7" function="internal">
        <lane id=":mne_7_0" index="0" disallow="pedestrian" speed="7.43" length="4.03" width="3.50" shape="404.30,362.21 400.30,361.75"/>
    </edge>
    <edge id=":mne_c0" function="crossing" crossingEdges="mne_je je_mne">
        <lane id=":mne_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="417.69,352.10 423.69,355.71" outlineShape="418.72,350.39 424.72,353.99 424.81,354.04 424.72,353.99 422.69,357.44 415.76,353.27 417.19,352.26"/>
    </edge>
    <edge id=":mne_c1" function="crossing" crossingEdges="mne_xn xn_mne">
        <lane id=":mne_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="402.30,363.50 402.30,356.50" outlineShape="400.30,363.50 400.30,356.50 404.30,356.35 404.30,363.98 403.46,363.72"/>
    </edge>
    <edge id=":mne_c2" function="crossing" crossingEdges="mne_jn jn_mne">
        <lane id=":mne_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.01" width="4.00" shape="411.31,374.21 405.79,369.89" outlineShape="410.15,375.84 404.48,371.40 406.25,368.99 406.64,368.01 412.59,372.67"/>
    </edge>
    <edge id=":mne_w0" function="walkingarea">
        <lane id=":mne_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.87" width="4.00" shape="410.07,375.78 411.68,376.85 414.67,373.19 417.24,369.72 419.56,366.30 421.76,362.80 424.01,359.09 426.44,355.02 426.44,355.02 424.72,353.99 421.88,358.82 419.80,362.41 418.02,365.34 416.11,368.16 413.59,371.43"/>
    </edge>
    <edge id=":mne_w1" function="walkingarea">
        <lane id=":mne_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.26" width="4.00" shape="418.72,350.39 417.01,349.36 400.30,354.50 400.30,356.50 404.91,356.33 408.90,355.82 412.28,354.97 415.04,353.78 417.19,352.26"/>
    </edge>
    <edge id=":mne_w2" function="walkingarea">
        <lane id=":mne_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.73" width="4.00" shape="400.30,363.50 400.30,365.50 402.82,370.28 404.34,371.58 404.56,371.46 406.25,368.99 407.03,367.01 406.82,365.48 405.63,364.38 403.46,363.72"/>
    </edge>
    <edge id=":mnw_0" function="internal">
        <lane id=":mnw_0_0" index="0" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="91.32,374.59 87.04,369.23 83.55,364.20 80.31,359.00 76.78,353.09"/>
    </edge>
    <edge id=":mnw_1" function="internal">
        <lane id=":mnw_1_0" index="0" disallow="pedestrian" speed="8.39" length="4.19" width="3.50" shape="91.32,374.59 89.44,370.84"/>
    </edge>
    <edge id=":mnw_6" function="internal">
        <lane id=":mnw_6_0" index="0" disallow="pedestrian" speed="8.39" length="19.82" width="3.50" shape="89.44,370.84 88.40,368.77 89.20,363.51 93.15,359.71 99.70,358.25"/>
    </edge>
    <edge id=":mnw_2" function="internal">
        <lane id=":mnw_2_0" index="0" disallow="pedestrian" speed="7.43" length="18.45" width="3.50" shape="99.70,361.75 93.83,362.42 90.95,364.45 91.07,367.82 94.18,372.54"/>
    </edge>
    <edge id=":mnw_3" function="internal">
        <lane id=":mnw_3_0" index="0" disallow="pedestrian" speed="13.70" length="25.52" width="3.50" shape="99.70,361.75 91.62,361.21 85.11,359.59 80.16,356.88 76.78,353.09"/>
    </edge>
    <edge id=":mnw_4" function="internal">
        <lane id=":mnw_4_0" index="0" disallow="pedestrian" speed="12.73" length="17.93" width="3.50" shape="79.78,351.29 82.59,354.33 86.85,356.51 92.55,357.81 95.70,358.01"/>
    </edge>
    <edge id=":mnw_5" function="internal">
        <lane id=":mnw_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.71" width="3.50" shape="79.78,351.29 83.29,357.16 86.47,362.28 89.91,367.22 94.18,372.54"/>
    </edge>
    <edge id=":mnw_7" function="internal">
        <lane id=":mnw_7_0" index="0" disallow="pedestrian" speed="12.73" length="4.01" width="3.50" shape="95.70,358.01 99.70,358.25"/>
    </edge>
    <edge id=":mnw_c0" function="crossing" crossingEdges="mnw_jn jn_mnw">
        <lane id=":mnw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.01" width="4.00" shape="94.21,369.89 88.69,374.21" outlineShape="95.52,371.40 89.85,375.84 87.41,372.67 93.36,368.01 95.44,371.46 95.66,371.58 97.18,370.28 99.70,365.50 99.70,363.50 96.54,363.72 94.37,364.38 93.18,365.48 92.97,367.01 93.36,368.01"/>
    </edge>
    <edge id=":mnw_c1" function="crossing" crossingEdges="mnw_xn xn_mnw">
        <lane id=":mnw_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="97.70,356.50 97.70,363.50" outlineShape="99.70,356.50 99.70,363.50 96.54,363.72 95.70,363.98 95.70,356.35"/>
    </edge>
    <edge id=":mnw_c2" function="crossing" crossingEdges="mnw_jw jw_mnw">
        <lane id=":mnw_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="76.31,355.71 82.31,352.10" outlineShape="75.19,354.04 81.36,350.34 81.45,350.28 81.28,350.39 82.81,352.26 84.24,353.27 77.31,357.44"/>
    </edge>
    <edge id=":mnw_w0" function="walkingarea">
        <lane id=":mnw_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.87" width="4.00" shape="75.28,353.99 73.56,355.02 75.99,359.09 78.24,362.80 80.44,366.30 82.76,369.72 85.33,373.19 88.32,376.85 89.84,375.56 89.93,375.78 86.41,371.43 83.89,368.16 81.98,365.34 80.20,362.41 78.12,358.82"/>
    </edge>
    <edge id=":mnw_w1" function="walkingarea">
        <lane id=":mnw_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.73" width="4.00" shape="95.44,371.46 95.66,371.58 97.18,370.28 99.70,365.50 99.70,363.50 96.54,363.72 94.37,364.38 93.18,365.48 92.97,367.01 93.75,368.99"/>
    </edge>
    <edge id=":mnw_w2" function="walkingarea">
        <lane id=":mnw_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.26" width="4.00" shape="99.70,356.50 99.70,354.50 82.99,349.36 81.28,350.39 82.81,352.26 84.96,353.78 87.72,354.97 91.10,355.82 95.09,356.33"/>
    </edge>
    <edge id=":mse_0" function="internal">
        <lane id=":mse_0_0" index="0" disallow="pedestrian" speed="12.73" length="17.93" width="3.50" shape="420.22,148.71 417.41,145.67 413.15,143.49 407.45,142.19 404.30,141.99"/>
    </edge>
    <edge id=":mse_1" function="internal">
        <lane id=":mse_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.71" width="3.50" shape="420.22,148.71 416.71,142.84 413.53,137.72 410.09,132.78 405.82,127.46"/>
    </edge>
    <edge id=":mse_6" function="internal">
        <lane id=":mse_6_0" index="0" disallow="pedestrian" speed="12.73" length="4.01" width="3.50" shape="404.30,141.99 400.30,141.75"/>
    </edge>
    <edge id=":mse_2" function="internal">
        <lane id=":mse_2_0" index="0" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="408.68,125.41 412.96,130.77 416.45,135.80 419.69,141.00 423.22,146.91"/>
    </edge>
    <edge id=":mse_3" function="internal">
        <lane id=":mse_3_0" index="0" disallow="pedestrian" speed="8.39" length="4.19" width="3.50" shape="408.68,125.41 410.56,129.16"/>
    </edge>
    <edge id=":mse_7" function="internal">
        <lane id=":mse_7_0" index="0" disallow="pedestrian" speed="8.39" length="19.82" width="3.50" shape="410.56,129.16 411.60,131.23 410.80,136.49 406.85,140.29 400.30,141.75"/>
    </edge>
    <edge id=":mse_4" function="internal">
        <lane id=":mse_4_0" index="0" disallow="pedestrian" speed="7.43" length="18.45" width="3.50" shape="400.30,138.25 406.17,137.58 409.05,135.55 408.93,132.18 405.82,127.46"/>
    </edge>
    <edge id=":mse_5" function="internal">
        <lane id=":mse_5_0" index="0" disallow="pedestrian" speed="13.70" length="25.52" width="3.50" shape="400.30,138.25 408.38,138.79 414.89,140.41 419.84,143.12 423.22,146.91"/>
    </edge>
    <edge id=":mse_c0" function="crossing" crossingEdges="mse_je je_mse">
        <lane id=":mse_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="423.69,144.29 417.69,147.90" outlineShape="424.81,145.96 418.72,149.61 417.19,147.74 415.76,146.73 422.69,142.56"/>
    </edge>
    <edge id=":mse_c1" function="crossing" crossingEdges="mse_js js_mse">
        <lane id=":mse_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.01" width="4.00" shape="405.79,130.11 411.31,125.79" outlineShape="404.56,128.54 410.07,124.22 412.59,127.33 406.64,131.99 406.25,131.01"/>
    </edge>
    <edge id=":mse_c2" function="crossing" crossingEdges="mse_xs xs_mse">
        <lane id=":mse_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="402.30,143.50 402.30,136.50" outlineShape="400.30,143.60 400.30,136.40 403.46,136.28 404.30,136.02 404.30,143.65"/>
    </edge>
    <edge id=":mse_w0" function="walkingarea">
        <lane id=":mse_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.26" width="4.00" shape="400.30,143.50 400.30,145.50 417.01,150.64 418.72,149.61 417.19,147.74 415.04,146.22 412.28,145.03 408.90,144.18 404.91,143.67"/>
    </edge>
    <edge id=":mse_w1" function="walkingarea">
        <lane id=":mse_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.87" width="4.00" shape="424.72,146.01 426.44,144.98 424.01,140.91 421.76,137.20 419.56,133.70 417.24,130.28 414.67,126.81 411.68,123.15 410.16,124.44 410.07,124.22 413.59,128.57 416.11,131.84 418.02,134.66 419.80,137.59 421.88,141.18"/>
    </edge>
    <edge id=":mse_w2" function="walkingarea">
        <lane id=":mse_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.73" width="4.00" shape="404.56,128.54 404.34,128.42 402.82,129.72 400.30,134.50 400.30,136.50 403.46,136.28 405.63,135.62 406.82,134.52 407.03,132.99 406.25,131.01"/>
    </edge>
    <edge id=":msw_0" function="internal">
        <lane id=":msw_0_0" index="0" disallow="pedestrian" speed="12.73" length="21.94" width="3.50" shape="99.70,141.75 92.55,142.19 86.85,143.49 82.59,145.67 79.78,148.71"/>
    </edge>
    <edge id=":msw_1" function="internal">
        <lane id=":msw_1_0" index="0" disallow="pedestrian" speed="8.39" length="24.02" width="3.50" shape="99.70,141.75 93.15,140.29 89.20,136.49 88.40,131.23 91.32,125.41"/>
    </edge>
    <edge id=":msw_2" function="internal">
        <lane id=":msw_2_0" index="0" disallow="pedestrian" speed="7.43" length="14.43" width="3.50" shape="94.18,127.46 91.07,132.18 90.95,135.55 93.83,137.58 95.70,137.79"/>
    </edge>
    <edge id=":msw_3" function="internal">
        <lane id=":msw_3_0" index="0" disallow="pedestrian" speed="13.89" length="25.71" width="3.50" shape="94.18,127.46 89.91,132.78 86.47,137.72 83.29,142.84 79.78,148.71"/>
    </edge>
    <edge id=":msw_6" function="internal">
        <lane id=":msw_6_0" index="0" disallow="pedestrian" speed="7.43" length="4.03" width="3.50" shape="95.70,137.79 99.70,138.25"/>
    </edge>
    <edge id=":msw_4" function="internal">
        <lane id=":msw_4_0" index="0" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="76.78,146.91 80.31,141.00 83.55,135.80 87.04,130.77 91.32,125.41"/>
    </edge>
    <edge id=":msw_5" function="internal">
        <lane id=":msw_5_0" index="0" disallow="pedestrian" speed="13.70" length="4.59" width="3.50" shape="76.78,146.91 79.83,143.49"/>
    </edge>
    <edge id=":msw_7" function="internal">
        <lane id=":msw_7_0" index="0" disallow="pedestrian" speed="13.70" length="20.94" width="3.50" shape="79.83,143.49 80.16,143.12 85.11,140.41 91.62,138.79 99.70,138.25"/>
    </edge>
    <edge id=":msw_c0" function="crossing" crossingEdges="msw_xs xs_msw">
        <lane id=":msw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="97.70,136.50 97.70,143.50" outlineShape="99.70,136.40 99.70,143.60 95.70,143.65 95.70,136.02 96.54,136.28"/>
    </edge>
    <edge id=":msw_c1" function="crossing" crossingEdges="msw_js js_msw">
        <lane id=":msw_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.01" width="4.00" shape="88.69,125.79 94.21,130.11" outlineShape="89.93,124.22 95.44,128.54 93.75,131.01 93.36,131.99 87.41,127.33"/>
    </edge>
    <edge id=":msw_c2" function="crossing" crossingEdges="msw_jw jw_msw">
        <lane id=":msw_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="82.31,147.90 76.31,144.29" outlineShape="81.28,149.61 75.28,146.01 77.31,142.56 84.24,146.73 82.81,147.74"/>
    </edge>
    <edge id=":msw_w0" function="walkingarea">
        <lane id=":msw_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.26" width="4.00" shape="81.28,149.61 82.99,150.64 99.70,145.50 99.70,143.50 95.09,143.67 91.10,144.18 87.72,145.03 84.96,146.22 82.81,147.74"/>
    </edge>
    <edge id=":msw_w1" function="walkingarea">
        <lane id=":msw_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.73" width="4.00" shape="99.70,136.50 99.70,134.50 97.18,129.72 95.66,128.42 95.44,128.54 93.75,131.01 92.97,132.99 93.18,134.52 94.37,135.62 96.54,136.28"/>
    </edge>
    <edge id=":msw_w2" function="walkingarea">
        <lane id=":msw_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.87" width="4.00" shape="89.93,124.22 88.32,123.15 85.33,126.81 82.76,130.28 80.44,133.70 78.24,137.20 75.99,140.91 73.56,144.98 73.56,144.98 75.28,146.01 78.12,141.18 80.20,137.59 81.98,134.66 83.89,131.84 86.41,128.57"/>
    </edge>
    <edge id=":re_0" function="internal">
        <lane id=":re_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.14" width="4.50" shape="282.34,255.25 279.14,255.75 276.04,257.26 273.06,259.78 270.18,263.31"/>
    </edge>
    <edge id=":re_1" function="internal">
        <lane id=":re_1_0" index="0" disallow="pedestrian" speed="11.11" length="11.01" width="3.50" shape="270.18,236.69 273.06,240.22 276.04,242.74 278.34,243.86"/>
        <lane id=":re_1_1" index="1" disallow="pedestrian" speed="11.11" length="12.57" width="3.50" shape="270.18,236.69 273.98,241.75 277.27,245.36 278.34,246.19"/>
    </edge>
    <edge id=":re_3" function="internal">
        <lane id=":re_3_0" index="0" disallow="pedestrian" speed="8.33" length="28.54" width="4.50" shape="270.18,236.69 273.68,243.35 274.84,250.00 273.68,256.65 270.18,263.31"/>
    </edge>
    <edge id=":re_4" function="internal">
        <lane id=":re_4_0" index="0" disallow="pedestrian" speed="11.11" length="4.13" width="3.50" shape="278.34,243.86 279.14,244.25 282.34,244.75"/>
        <lane id=":re_4_1" index="1" disallow="pedestrian" speed="11.11" length="4.57" width="3.50" shape="278.34,246.19 280.06,247.53 282.34,248.25"/>
    </edge>
    <edge id=":re_c0" function="crossing" crossingEdges="re_je je_re">
        <lane id=":re_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="280.34,243.00 280.34,257.00" outlineShape="282.34,242.90 282.34,257.00 280.67,257.21 278.98,257.84 278.34,258.24 278.34,241.76 278.98,242.16 280.67,242.79"/>
    </edge>
    <edge id=":re_w0" function="walkingarea">
        <lane id=":re_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.30" width="4.00" shape="273.01,263.18 274.65,264.33 282.34,259.00 282.34,257.00 280.67,257.21 278.98,257.84 277.27,258.90 275.54,260.38 273.79,262.28"/>
    </edge>
    <edge id=":re_w1" function="walkingarea">
        <lane id=":re_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.30" width="4.00" shape="282.34,243.00 282.34,241.00 274.65,235.67 273.01,236.82 273.79,237.72 275.54,239.62 277.27,241.10 278.98,242.16 280.67,242.79"/>
    </edge>
    <edge id=":rn_0" function="internal">
        <lane id=":rn_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.14" width="4.50" shape="244.75,282.34 244.25,279.14 242.74,276.04 240.22,273.06 236.69,270.18"/>
    </edge>
    <edge id=":rn_1" function="internal">
        <lane id=":rn_1_0" index="0" disallow="pedestrian" speed="11.11" length="11.01" width="3.50" shape="263.31,270.18 259.78,273.06 257.26,276.04 256.14,278.34"/>
        <lane id=":rn_1_1" index="1" disallow="pedestrian" speed="11.11" length="12.57" width="3.50" shape="263.31,270.18 258.25,273.98 254.64,277.27 253.81,278.34"/>
    </edge>
    <edge id=":rn_3" function="internal">
        <lane id=":rn_3_0" index="0" disallow="pedestrian" speed="8.33" length="28.54" width="4.50" shape="263.31,270.18 256.65,273.68 250.00,274.84 243.35,273.68 236.69,270.18"/>
    </edge>
    <edge id=":rn_4" function="internal">
        <lane id=":rn_4_0" index="0" disallow="pedestrian" speed="11.11" length="4.13" width="3.50" shape="256.14,278.34 255.75,279.14 255.25,282.34"/>
        <lane id=":rn_4_1" index="1" disallow="pedestrian" speed="11.11" length="4.57" width="3.50" shape="253.81,278.34 252.47,280.06 251.75,282.34"/>
    </edge>
    <edge id=":rn_c0" function="crossing" crossingEdges="rn_xn xn_rn">
        <lane id=":rn_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="257.00,280.34 243.00,280.34" outlineShape="257.00,282.34 242.90,282.34 242.79,280.67 242.16,278.98 241.76,278.34 258.24,278.34 257.84,278.98 257.21,280.67"/>
    </edge>
    <edge id=":rn_w0" function="walkingarea">
        <lane id=":rn_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.30" width="4.00" shape="236.82,273.01 235.67,274.65 241.00,282.34 243.00,282.34 242.79,280.67 242.16,278.98 241.10,277.27 239.62,275.54 237.72,273.79"/>
    </edge>
    <edge id=":rn_w1" function="walkingarea">
        <lane id=":rn_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.30" width="4.00" shape="257.00,282.34 259.00,282.34 264.33,274.65 263.18,273.01 262.28,273.79 260.38,275.54 258.90,277.27 257.84,278.98 257.21,280.67"/>
    </edge>
    <edge id=":rs_0" function="internal">
        <lane id=":rs_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.14" width="4.50" shape="255.25,217.66 255.75,220.86 257.26,223.96 259.78,226.94 263.31,229.82"/>
    </edge>
    <edge id=":rs_1" function="internal">
        <lane id=":rs_1_0" index="0" disallow="pedestrian" speed="11.11" length="11.01" width="3.50" shape="236.69,229.82 240.22,226.94 242.74,223.96 243.86,221.66"/>
        <lane id=":rs_1_1" index="1" disallow="pedestrian" speed="11.11" length="12.57" width="3.50" shape="236.69,229.82 241.75,226.02 245.36,222.73 246.19,221.66"/>
    </edge>
    <edge id=":rs_3" function="internal">
        <lane id=":rs_3_0" index="0" disallow="pedestrian" speed="8.33" length="28.54" width="4.50" shape="236.69,229.82 243.35,226.32 250.00,225.16 256.65,226.32 263.31,229.82"/>
    </edge>
    <edge id=":rs_4" function="internal">
        <lane id=":rs_4_0" index="0" disallow="pedestrian" speed="11.11" length="4.13" width="3.50" shape="243.86,221.66 244.25,220.86 244.75,217.66"/>
        <lane id=":rs_4_1" index="1" disallow="pedestrian" speed="11.11" length="4.57" width="3.50" shape="246.19,221.66 247.53,219.94 248.25,217.66"/>
    </edge>
    <edge id=":rs_c0" function="crossing" crossingEdges="rs_xs xs_rs">
        <lane id=":rs_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="243.00,219.66 257.00,219.66" outlineShape="242.90,217.66 257.00,217.66 257.21,219.33 257.84,221.02 258.24,221.66 241.76,221.66 242.16,221.02 242.79,219.33"/>
    </edge>
    <edge id=":rs_w0" function="walkingarea">
        <lane id=":rs_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.30" width="4.00" shape="263.18,226.99 264.33,225.35 259.00,217.66 257.00,217.66 257.21,219.33 257.84,221.02 258.90,222.73 260.38,224.46 262.28,226.21"/>
    </edge>
    <edge id=":rs_w1" function="walkingarea">
        <lane id=":rs_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.30" width="4.00" shape="243.00,217.66 241.00,217.66 235.67,225.35 236.82,226.99 237.72,226.21 239.62,224.46 241.10,222.73 242.16,221.02 242.79,219.33"/>
    </edge>
    <edge id=":rw_0" function="internal">
        <lane id=":rw_0_0" index="0" disallow="pedestrian" speed="11.11" length="11.01" width="3.50" shape="229.82,263.31 226.94,259.78 223.96,257.26 221.66,256.14"/>
        <lane id=":rw_0_1" index="1" disallow="pedestrian" speed="11.11" length="12.57" width="3.50" shape="229.82,263.31 226.02,258.25 222.73,254.64 221.66,253.81"/>
    </edge>
    <edge id=":rw_2" function="internal">
        <lane id=":rw_2_0" index="0" disallow="pedestrian" speed="8.33" length="28.54" width="4.50" shape="229.82,263.31 226.32,256.65 225.16,250.00 226.32,243.35 229.82,236.69"/>
    </edge>
    <edge id=":rw_4" function="internal">
        <lane id=":rw_4_0" index="0" disallow="pedestrian" speed="11.11" length="4.13" width="3.50" shape="221.66,256.14 220.86,255.75 217.66,255.25"/>
        <lane id=":rw_4_1" index="1" disallow="pedestrian" speed="11.11" length="4.57" width="3.50" shape="221.66,253.81 219.94,252.47 217.66,251.75"/>
    </edge>
    <edge id=":rw_3" function="internal">
        <lane id=":rw_3_0" index="0" disallow="pedestrian" speed="11.11" length="15.14" width="4.50" shape="217.66,244.75 220.86,244.25 223.96,242.74 226.94,240.22 229.82,236.69"/>
    </edge>
    <edge id=":rw_c0" function="crossing" crossingEdges="rw_jw jw_rw">
        <lane id=":rw_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="219.66,257.00 219.66,243.00" outlineShape="217.66,257.00 217.66,242.90 219.33,242.79 221.02,242.16 221.66,241.76 221.66,258.24 221.02,257.84 219.33,257.21"/>
    </edge>
    <edge id=":rw_w0" function="walkingarea">
        <lane id=":rw_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.30" width="4.00" shape="217.66,257.00 217.66,259.00 225.35,264.33 226.99,263.18 226.21,262.28 224.46,260.38 222.73,258.90 221.02,257.84 219.33,257.21"/>
    </edge>
    <edge id=":rw_w1" function="walkingarea">
        <lane id=":rw_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.30" width="4.00" shape="226.99,236.82 225.35,235.67 217.66,241.00 217.66,243.00 219.33,242.79 221.02,242.16 222.73,241.10 224.46,239.62 226.21,237.72"/>
    </edge>
    <edge id=":xn_0" function="internal">
        <lane id=":xn_0_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="244.75,371.50 244.14,367.23 242.31,364.19 239.27,362.36 239.00,362.32"/>
    </edge>
    <edge id=":xn_1" function="internal">
        <lane id=":xn_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="244.75,371.50 244.75,348.50"/>
        <lane id=":xn_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="248.25,371.50 248.25,348.50"/>
    </edge>
    <edge id=":xn_3" function="internal">
        <lane id=":xn_3_0" index="0" disallow="pedestrian" speed="10.33" length="4.86" width="3.50" shape="248.25,371.50 249.11,366.71"/>
    </edge>
    <edge id=":xn_14" function="internal">
        <lane id=":xn_14_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="239.00,362.32 235.00,361.75"/>
    </edge>
    <edge id=":xn_15" function="internal">
        <lane id=":xn_15_0" index="0" disallow="pedestrian" speed="10.33" length="19.39" width="3.50" shape="249.11,366.71 249.30,365.70 252.44,361.56 257.67,359.08 265.00,358.25"/>
    </edge>
    <edge id=":xn_4" function="internal">
        <lane id=":xn_4_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="265.00,361.75 260.73,362.36 257.69,364.19 255.86,367.23 255.82,367.50"/>
    </edge>
    <edge id=":xn_5" function="internal">
        <lane id=":xn_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="265.00,361.75 235.00,361.75"/>
    </edge>
    <edge id=":xn_6" function="internal">
        <lane id=":xn_6_0" index="0" disallow="pedestrian" speed="10.33" length="7.37" width="3.50" shape="265.00,361.75 257.67,360.92"/>
    </edge>
    <edge id=":xn_16" function="internal">
        <lane id=":xn_16_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="255.82,367.50 255.25,371.50"/>
    </edge>
    <edge id=":xn_17" function="internal">
        <lane id=":xn_17_0" index="0" disallow="pedestrian" speed="10.33" length="16.88" width="3.50" shape="257.67,360.92 252.44,358.44 249.30,354.30 248.25,348.50"/>
    </edge>
    <edge id=":xn_7" function="internal">
        <lane id=":xn_7_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="255.25,348.50 255.86,352.77 257.69,355.81 260.73,357.64 261.00,357.68"/>
    </edge>
    <edge id=":xn_8" function="internal">
        <lane id=":xn_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="255.25,348.50 255.25,371.50"/>
        <lane id=":xn_8_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="251.75,348.50 251.75,371.50"/>
    </edge>
    <edge id=":xn_10" function="internal">
        <lane id=":xn_10_0" index="0" disallow="pedestrian" speed="10.33" length="4.86" width="3.50" shape="251.75,348.50 250.89,353.29"/>
    </edge>
    <edge id=":xn_18" function="internal">
        <lane id=":xn_18_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="261.00,357.68 265.00,358.25"/>
    </edge>
    <edge id=":xn_19" function="internal">
        <lane id=":xn_19_0" index="0" disallow="pedestrian" speed="10.33" length="19.39" width="3.50" shape="250.89,353.29 250.70,354.30 247.56,358.44 242.33,360.92 235.00,361.75"/>
    </edge>
    <edge id=":xn_11" function="internal">
        <lane id=":xn_11_0" index="0" disallow="pedestrian" speed="8.42" length="11.68" width="3.50" shape="235.00,358.25 239.27,357.64 242.31,355.81 244.14,352.77 244.18,352.50"/>
    </edge>
    <edge id=":xn_12" function="internal">
        <lane id=":xn_12_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="235.00,358.25 265.00,358.25"/>
    </edge>
    <edge id=":xn_13" function="internal">
        <lane id=":xn_13_0" index="0" disallow="pedestrian" speed="10.33" length="7.37" width="3.50" shape="235.00,358.25 242.33,359.08"/>
    </edge>
    <edge id=":xn_20" function="internal">
        <lane id=":xn_20_0" index="0" disallow="pedestrian" speed="8.42" length="4.04" width="3.50" shape="244.18,352.50 244.75,348.50"/>
    </edge>
    <edge id=":xn_21" function="internal">
        <lane id=":xn_21_0" index="0" disallow="pedestrian" speed="10.33" length="16.88" width="3.50" shape="242.33,359.08 247.56,361.56 250.70,365.70 251.75,371.50"/>
    </edge>
    <edge id=":xn_c0" function="crossing" crossingEdges="xn_jn jn_xn">
        <lane id=":xn_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="257.00,369.50 243.00,369.50" outlineShape="257.00,371.50 242.90,371.50 242.78,369.06 242.26,367.50 257.74,367.50 257.22,369.06"/>
    </edge>
    <edge id=":xn_c1" function="crossing" crossingEdges="xn_mne mne_xn">
        <lane id=":xn_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="263.00,356.50 263.00,363.50" outlineShape="265.00,356.50 265.00,363.50 262.56,363.72 261.00,364.24 261.00,355.76 262.56,356.28"/>
    </edge>
    <edge id=":xn_c2" function="crossing" crossingEdges="xn_rn rn_xn">
        <lane id=":xn_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="243.00,350.50 257.00,350.50" outlineShape="242.90,348.50 257.00,348.50 257.22,350.94 257.74,352.50 242.26,352.50 242.78,350.94"/>
    </edge>
    <edge id=":xn_c3" function="crossing" crossingEdges="xn_mnw mnw_xn">
        <lane id=":xn_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="237.00,363.50 237.00,356.50" outlineShape="235.00,363.50 235.00,356.50 237.44,356.28 239.00,355.76 239.00,364.24 237.44,363.72"/>
    </edge>
    <edge id=":xn_w0" function="walkingarea">
        <lane id=":xn_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="235.00,363.50 235.00,365.50 241.00,371.50 243.00,371.50 242.78,369.06 242.11,367.06 241.00,365.50 239.44,364.39 237.44,363.72"/>
    </edge>
    <edge id=":xn_w1" function="walkingarea">
        <lane id=":xn_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="257.00,371.50 259.00,371.50 265.00,365.50 265.00,363.50 262.56,363.72 260.56,364.39 259.00,365.50 257.89,367.06 257.22,369.06"/>
    </edge>
    <edge id=":xn_w2" function="walkingarea">
        <lane id=":xn_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="265.00,356.50 265.00,354.50 259.00,348.50 257.00,348.50 257.22,350.94 257.89,352.94 259.00,354.50 260.56,355.61 262.56,356.28"/>
    </edge>
    <edge id=":xn_w3" function="walkingarea">
        <lane id=":xn_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="243.00,348.50 241.00,348.50 235.00,354.50 235.00,356.50 237.44,356.28 239.44,355.61 241.00,354.50 242.11,352.94 242.78,350.94"/>
    </edge>
    <edge id=":xs_0" function="internal">
        <lane id=":xs_0_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="244.75,151.50 244.14,147.23 242.31,144.19 239.27,142.36 235.00,141.75"/>
    </edge>
    <edge id=":xs_1" function="internal">
        <lane id=":xs_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="244.75,151.50 244.75,128.50"/>
        <lane id=":xs_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="248.25,151.50 248.25,128.50"/>
    </edge>
    <edge id=":xs_3" function="internal">
        <lane id=":xs_3_0" index="0" disallow="pedestrian" speed="10.33" length="24.26" width="3.50" shape="248.25,151.50 249.30,145.70 252.44,141.56 257.67,139.08 265.00,138.25"/>
    </edge>
    <edge id=":xs_4" function="internal">
        <lane id=":xs_4_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="265.00,141.75 260.73,142.36 257.69,144.19 255.86,147.23 255.25,151.50"/>
    </edge>
    <edge id=":xs_5" function="internal">
        <lane id=":xs_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="265.00,141.75 235.00,141.75"/>
    </edge>
    <edge id=":xs_6" function="internal">
        <lane id=":xs_6_0" index="0" disallow="pedestrian" speed="10.33" length="24.26" width="3.50" shape="265.00,141.75 257.67,140.92 252.44,138.44 249.30,134.30 248.25,128.50"/>
    </edge>
    <edge id=":xs_7" function="internal">
        <lane id=":xs_7_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="255.25,128.50 255.86,132.77 257.69,135.81 260.73,137.64 265.00,138.25"/>
    </edge>
    <edge id=":xs_8" function="internal">
        <lane id=":xs_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="255.25,128.50 255.25,151.50"/>
        <lane id=":xs_8_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="251.75,128.50 251.75,151.50"/>
    </edge>
    <edge id=":xs_10" function="internal">
        <lane id=":xs_10_0" index="0" disallow="pedestrian" speed="10.33" length="24.26" width="3.50" shape="251.75,128.50 250.70,134.30 247.56,138.44 242.33,140.92 235.00,141.75"/>
    </edge>
    <edge id=":xs_11" function="internal">
        <lane id=":xs_11_0" index="0" disallow="pedestrian" speed="8.42" length="15.72" width="3.50" shape="235.00,138.25 239.27,137.64 242.31,135.81 244.14,132.77 244.75,128.50"/>
    </edge>
    <edge id=":xs_12" function="internal">
        <lane id=":xs_12_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.50" shape="235.00,138.25 265.00,138.25"/>
    </edge>
    <edge id=":xs_13" function="internal">
        <lane id=":xs_13_0" index="0" disallow="pedestrian" speed="10.33" length="24.26" width="3.50" shape="235.00,138.25 242.33,139.08 247.56,141.56 250.70,145.70 251.75,151.50"/>
    </edge>
    <edge id=":xs_c0" function="crossing" crossingEdges="xs_rs rs_xs">
        <lane id=":xs_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="257.00,149.50 243.00,149.50" outlineShape="257.00,151.50 242.90,151.50 242.78,149.06 242.26,147.50 257.74,147.50 257.22,149.06"/>
    </edge>
    <edge id=":xs_c1" function="crossing" crossingEdges="xs_mse mse_xs">
        <lane id=":xs_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="263.00,136.50 263.00,143.50" outlineShape="265.00,136.40 265.00,143.60 262.56,143.72 261.00,144.24 261.00,135.76 262.56,136.28"/>
    </edge>
    <edge id=":xs_c2" function="crossing" crossingEdges="xs_js js_xs">
        <lane id=":xs_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="243.00,130.50 257.00,130.50" outlineShape="242.90,128.50 257.00,128.50 257.22,130.94 257.74,132.50 242.26,132.50 242.78,130.94"/>
    </edge>
    <edge id=":xs_c3" function="crossing" crossingEdges="xs_msw msw_xs">
        <lane id=":xs_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="237.00,143.50 237.00,136.50" outlineShape="235.00,143.60 235.00,136.40 237.44,136.28 239.00,135.76 239.00,144.24 237.44,143.72"/>
    </edge>
    <edge id=":xs_w0" function="walkingarea">
        <lane id=":xs_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="235.00,143.50 235.00,145.50 241.00,151.50 243.00,151.50 242.78,149.06 242.11,147.06 241.00,145.50 239.44,144.39 237.44,143.72"/>
    </edge>
    <edge id=":xs_w1" function="walkingarea">
        <lane id=":xs_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="257.00,151.50 259.00,151.50 265.00,145.50 265.00,143.50 262.56,143.72 260.56,144.39 259.00,145.50 257.89,147.06 257.22,149.06"/>
    </edge>
    <edge id=":xs_w2" function="walkingarea">
        <lane id=":xs_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="265.00,136.50 265.00,134.50 259.00,128.50 257.00,128.50 257.22,130.94 257.89,132.94 259.00,134.50 260.56,135.61 262.56,136.28"/>
    </edge>
    <edge id=":xs_w3" function="walkingarea">
        <lane id=":xs_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="243.00,128.50 241.00,128.50 235.00,134.50 235.00,136.50 237.44,136.28 239.44,135.61 241.00,134.50 242.11,132.94 242.78,130.94"/>
    </edge>

    <edge id="je_mne" from="je" to="mne" priority="3" shape="450.00,250.00 449.31,266.62 447.24,283.12 443.80,299.40 439.03,315.33 432.94,330.82 425.60,345.74 417.03,360.00">
        <lane id="je_mne_0" index="0" allow="pedestrian" speed="13.89" length="93.66" width="2.00" shape="453.86,265.41 453.80,266.99 451.68,283.87 448.16,300.51 443.29,316.80 437.06,332.64 429.55,347.90 425.58,354.51"/>
        <lane id="je_mne_1" index="1" disallow="pedestrian" speed="13.89" length="93.66" width="3.50" shape="451.12,265.30 451.06,266.77 448.97,283.41 445.50,299.83 440.69,315.90 434.54,331.53 427.14,346.58 423.22,353.09"/>
    </edge>
    <edge id="je_mse" from="je" to="mse" priority="3" shape="450.00,250.00 449.31,233.38 447.24,216.88 443.80,200.60 439.03,184.67 432.94,169.18 425.60,154.26 417.03,140.00">
        <lane id="je_mse_0" index="0" allow="pedestrian" speed="13.89" length="90.53" width="2.00" shape="444.87,234.96 444.82,233.75 442.80,217.63 439.44,201.71 434.77,186.14 428.82,171.00 421.65,156.42 417.87,150.13"/>
        <lane id="je_mse_1" index="1" disallow="pedestrian" speed="13.89" length="90.53" width="3.50" shape="447.62,234.85 447.56,233.53 445.51,217.17 442.10,201.03 437.37,185.24 431.34,169.89 424.06,155.10 420.22,148.71"/>
    </edge>
    <edge id="je_re" from="je" to="re" priority="2">
        <lane id="je_re_0" index="0" allow="pedestrian" speed="13.89" length="155.78" width="2.00" shape="438.12,258.00 282.34,258.00"/>
        <lane id="je_re_1" index="1" disallow="pedestrian" speed="13.89" length="155.78" width="3.50" shape="438.12,255.25 282.34,255.25"/>
        <lane id="je_re_2" index="2" disallow="pedestrian" speed="13.89" length="155.78" width="3.50" shape="438.12,251.75 282.34,251.75"/>
    </edge>
    <edge id="jn_mne" from="jn" to="mne" priority="3" shape="250.00,450.00 266.46,449.32 282.80,447.29 298.92,443.92 314.71,439.24 330.06,433.28 344.87,426.07 359.03,417.67 372.46,408.13 385.05,397.52 396.73,385.90 407.42,373.37 417.03,360.00">
        <lane id="jn_mne_0" index="0" allow="pedestrian" speed="13.89" length="162.83" width="2.00" shape="265.04,444.87 266.09,444.83 282.06,442.85 297.82,439.55 313.25,434.98 328.26,429.15 342.73,422.11 356.57,413.89 369.70,404.57 382.01,394.20 393.43,382.84 403.58,370.93"/>
        <lane id="jn_mne_1" index="1" disallow="pedestrian" speed="13.89" length="162.83" width="3.50" shape="265.15,447.62 266.32,447.57 282.51,445.56 298.49,442.22 314.14,437.58 329.36,431.67 344.04,424.53 358.08,416.20 371.39,406.75 383.87,396.23 395.45,384.71 405.82,372.54"/>
    </edge>
    <edge id="jn_mnw" from="jn" to="mnw" priority="3" shape="250.00,450.00 233.54,449.32 217.20,447.29 201.08,443.92 185.29,439.24 169.94,433.28 155.13,426.07 140.97,417.67 127.54,408.13 114.95,397.52 103.27,385.90 92.58,373.37 82.97,360.00">
        <lane id="jn_mnw_0" index="0" allow="pedestrian" speed="13.89" length="168.50" width="2.00" shape="234.59,453.87 233.17,453.81 216.46,451.73 199.98,448.29 183.83,443.50 168.14,437.41 152.99,430.03 138.51,421.45 124.78,411.69 111.91,400.84 99.97,388.96 89.08,376.20"/>
        <lane id="jn_mnw_1" index="1" disallow="pedestrian" speed="13.89" length="168.50" width="3.50" shape="234.71,451.12 233.40,451.07 216.91,449.02 200.65,445.62 184.72,440.90 169.24,434.89 154.30,427.61 140.02,419.14 126.47,409.51 113.77,398.81 101.99,387.09 91.32,374.59"/>
    </edge>
    <edge id="jn_xn" from="jn" to="xn" priority="1">
        <lane id="jn_xn_0" index="0" allow="pedestrian" speed="13.89" length="66.62" width="2.00" shape="242.00,438.12 242.00,371.50"/>
        <lane id="jn_xn_1" index="1" disallow="pedestrian" speed="13.89" length="66.62" width="3.50" shape="244.75,438.12 244.75,371.50"/>
        <lane id="jn_xn_2" index="2" disallow="pedestrian" speed="13.89" length="66.62" width="3.50" shape="248.25,438.12 248.25,371.50"/>
    </edge>
    <edge id="js_mse" from="js" to="mse" priority="3" shape="250.00,50.00 266.46,50.68 282.80,52.71 298.92,56.08 314.71,60.76 330.06,66.72 344.87,73.93 359.03,82.33 372.46,91.87 385.05,102.48 396.73,114.10 407.42,126.63 417.03,140.00">
        <lane id="js_mse_0" index="0" allow="pedestrian" speed="13.89" length="168.50" width="2.00" shape="265.41,46.13 266.83,46.19 283.54,48.27 300.02,51.71 316.17,56.50 331.86,62.59 347.01,69.97 361.49,78.55 375.22,88.31 388.09,99.16 400.03,111.04 410.92,123.80"/>
        <lane id="js_mse_1" index="1" disallow="pedestrian" speed="13.89" length="168.50" width="3.50" shape="265.29,48.88 266.60,48.93 283.09,50.98 299.35,54.38 315.28,59.10 330.76,65.11 345.70,72.39 359.98,80.86 373.53,90.49 386.23,101.19 398.01,112.91 408.68,125.41"/>
    </edge>
    <edge id="js_msw" from="js" to="msw" priority="3" shape="250.00,50.00 233.54,50.68 217.20,52.71 201.08,56.08 185.29,60.76 169.94,66.72 155.13,73.93 140.97,82.33 127.54,91.87 114.95,102.48 103.27,114.10 92.58,126.63 82.97,140.00">
        <lane id="js_msw_0" index="0" allow="pedestrian" speed="13.89" length="162.83" width="2.00" shape="234.96,55.13 233.91,55.17 217.94,57.15 202.18,60.45 186.75,65.02 171.74,70.85 157.27,77.89 143.43,86.11 130.30,95.43 117.99,105.80 106.57,117.16 96.42,129.07"/>
        <lane id="js_msw_1" index="1" disallow="pedestrian" speed="13.89" length="162.83" width="3.50" shape="234.85,52.38 233.68,52.43 217.49,54.44 201.51,57.78 185.86,62.42 170.64,68.33 155.96,75.47 141.92,83.80 128.61,93.25 116.13,103.77 104.55,115.29 94.18,127.46"/>
    </edge>
    <edge id="js_xs" from="js" to="xs" priority="2">
        <lane id="js_xs_0" index="0" allow="pedestrian" speed="13.89" length="66.62" width="2.00" shape="258.00,61.88 258.00,128.50"/>
        <lane id="js_xs_1" index="1" disallow="pedestrian" speed="13.89" length="66.62" width="3.50" shape="255.25,61.88 255.25,128.50"/>
        <lane id="js_xs_2" index="2" disallow="pedestrian" speed="13.89" length="66.62" width="3.50" shape="251.75,61.88 251.75,128.50"/>
    </edge>
    <edge id="jw_mnw" from="jw" to="mnw" priority="3" shape="50.00,250.00 50.69,266.62 52.76,283.12 56.20,299.40 60.97,315.33 67.06,330.82 74.40,345.74 82.97,360.00">
        <lane id="jw_mnw_0" index="0" allow="pedestrian" speed="13.89" length="90.53" width="2.00" shape="55.13,265.04 55.18,266.25 57.20,282.37 60.56,298.29 65.23,313.86 71.18,329.00 78.35,343.58 82.13,349.87"/>
        <lane id="jw_mnw_1" index="1" disallow="pedestrian" speed="13.89" length="90.53" width="3.50" shape="52.38,265.15 52.44,266.47 54.49,282.83 57.90,298.97 62.63,314.76 68.66,330.11 75.94,344.90 79.78,351.29"/>
    </edge>
    <edge id="jw_msw" from="jw" to="msw" priority="3" shape="50.00,250.00 50.69,233.38 52.76,216.88 56.20,200.60 60.97,184.67 67.06,169.18 74.40,154.26 82.97,140.00">
        <lane id="jw_msw_0" index="0" allow="pedestrian" speed="13.89" length="93.66" width="2.00" shape="46.14,234.59 46.20,233.01 48.32,216.13 51.84,199.49 56.71,183.20 62.94,167.36 70.45,152.10 74.42,145.49"/>
        <lane id="jw_msw_1" index="1" disallow="pedestrian" speed="13.89" length="93.66" width="3.50" shape="48.88,234.70 48.94,233.23 51.03,216.59 54.50,200.17 59.31,184.10 65.46,168.47 72.86,153.42 76.78,146.91"/>
    </edge>
    <edge id="jw_rw" from="jw" to="rw" priority="2">
        <lane id="jw_rw_0" index="0" allow="pedestrian" speed="13.89" length="155.78" width="2.00" shape="61.88,242.00 217.66,242.00"/>
        <lane id="jw_rw_1" index="1" disallow="pedestrian" speed="13.89" length="155.78" width="3.50" shape="61.88,244.75 217.66,244.75"/>
        <lane id="jw_rw_2" index="2" disallow="pedestrian" speed="13.89" length="155.78" width="3.50" shape="61.88,248.25 217.66,248.25"/>
    </edge>
    <edge id="mne_je" from="mne" to="je" priority="3" shape="417.03,360.00 425.60,345.74 432.94,330.82 439.03,315.33 443.80,299.40 447.24,283.12 449.31,266.62 450.00,250.00">
        <lane id="mne_je_0" index="0" allow="pedestrian" speed="13.89" length="90.53" width="2.00" shape="417.87,349.87 421.65,343.58 428.82,329.00 434.77,313.86 439.44,298.29 442.80,282.37 444.82,266.25 444.87,265.04"/>
        <lane id="mne_je_1" index="1" disallow="pedestrian" speed="13.89" length="90.53" width="3.50" shape="420.22,351.29 424.06,344.90 431.34,330.11 437.37,314.76 442.10,298.97 445.51,282.83 447.56,266.47 447.62,265.15"/>
    </edge>
    <edge id="mne_jn" from="mne" to="jn" priority="3" shape="417.03,360.00 407.42,373.37 396.73,385.90 385.05,397.52 372.46,408.13 359.03,417.67 344.87,426.07 330.06,433.28 314.71,439.24 298.92,443.92 282.80,447.29 266.46,449.32 250.00,450.00">
        <lane id="mne_jn_0" index="0" allow="pedestrian" speed="13.89" length="168.50" width="2.00" shape="410.92,376.20 400.03,388.96 388.09,400.84 375.22,411.69 361.49,421.45 347.01,430.03 331.86,437.41 316.17,443.50 300.02,448.29 283.54,451.73 266.83,453.81 265.41,453.87"/>
        <lane id="mne_jn_1" index="1" disallow="pedestrian" speed="13.89" length="168.50" width="3.50" shape="408.68,374.59 398.01,387.09 386.23,398.81 373.53,409.51 359.98,419.14 345.70,427.61 330.76,434.89 315.28,440.90 299.35,445.62 283.09,449.02 266.60,451.07 265.29,451.12"/>
    </edge>
    <edge id="mne_xn" from="mne" to="xn" priority="2">
        <lane id="mne_xn_0" index="0" allow="pedestrian" speed="13.89" length="135.30" width="2.00" shape="400.30,364.50 265.00,364.50"/>
        <lane id="mne_xn_1" index="1" disallow="pedestrian" speed="13.89" length="135.30" width="3.50" shape="400.30,361.75 265.00,361.75"/>
    </edge>
    <edge id="mnw_jn" from="mnw" to="jn" priority="3" shape="82.97,360.00 92.58,373.37 103.27,385.90 114.95,397.52 127.54,408.13 140.97,417.67 155.13,426.07 169.94,433.28 185.29,439.24 201.08,443.92 217.20,447.29 233.54,449.32 250.00,450.00">
        <lane id="mnw_jn_0" index="0" allow="pedestrian" speed="13.89" length="162.83" width="2.00" shape="96.42,370.93 106.57,382.84 117.99,394.20 130.30,404.57 143.43,413.89 157.27,422.11 171.74,429.15 186.75,434.98 202.18,439.55 217.94,442.85 233.91,444.83 234.96,444.87"/>
        <lane id="mnw_jn_1" index="1" disallow="pedestrian" speed="13.89" length="162.83" width="3.50" shape="94.18,372.54 104.55,384.71 116.13,396.23 128.61,406.75 141.92,416.20 155.96,424.53 170.64,431.67 185.86,437.58 201.51,442.22 217.49,445.56 233.68,447.57 234.85,447.62"/>
    </edge>
    <edge id="mnw_jw" from="mnw" to="jw" priority="3" shape="82.97,360.00 74.40,345.74 67.06,330.82 60.97,315.33 56.20,299.40 52.76,283.12 50.69,266.62 50.00,250.00">
        <lane id="mnw_jw_0" index="0" allow="pedestrian" speed="13.89" length="93.66" width="2.00" shape="74.42,354.51 70.45,347.90 62.94,332.64 56.71,316.80 51.84,300.51 48.32,283.87 46.20,266.99 46.14,265.41"/>
        <lane id="mnw_jw_1" index="1" disallow="pedestrian" speed="13.89" length="93.66" width="3.50" shape="76.78,353.09 72.86,346.58 65.46,331.53 59.31,315.90 54.50,299.83 51.03,283.41 48.94,266.77 48.88,265.30"/>
    </edge>
    <edge id="mnw_xn" from="mnw" to="xn" priority="2">
        <lane id="mnw_xn_0" index="0" allow="pedestrian" speed="13.89" length="135.30" width="2.00" shape="99.70,355.50 235.00,355.50"/>
        <lane id="mnw_xn_1" index="1" disallow="pedestrian" speed="13.89" length="135.30" width="3.50" shape="99.70,358.25 235.00,358.25"/>
    </edge>
    <edge id="mse_je" from="mse" to="je" priority="3" shape="417.03,140.00 425.60,154.26 432.94,169.18 439.03,184.67 443.80,200.60 447.24,216.88 449.31,233.38 450.00,250.00">
        <lane id="mse_je_0" index="0" allow="pedestrian" speed="13.89" length="93.66" width="2.00" shape="425.58,145.49 429.55,152.10 437.06,167.36 443.29,183.20 448.16,199.49 451.68,216.13 453.80,233.01 453.86,234.59"/>
        <lane id="mse_je_1" index="1" disallow="pedestrian" speed="13.89" length="93.66" width="3.50" shape="423.22,146.91 427.14,153.42 434.54,168.47 440.69,184.10 445.50,200.17 448.97,216.59 451.06,233.23 451.12,234.70"/>
    </edge>
    <edge id="mse_js" from="mse" to="js" priority="3" shape="417.03,140.00 407.42,126.63 396.73,114.10 385.05,102.48 372.46,91.87 359.03,82.33 344.87,73.93 330.06,66.72 314.71,60.76 298.92,56.08 282.80,52.71 266.46,50.68 250.00,50.00">
        <lane id="mse_js_0" index="0" allow="pedestrian" speed="13.89" length="162.83" width="2.00" shape="403.58,129.07 393.43,117.16 382.01,105.80 369.70,95.43 356.57,86.11 342.73,77.89 328.26,70.85 313.25,65.02 297.82,60.45 282.06,57.15 266.09,55.17 265.04,55.13"/>
        <lane id="mse_js_1" index="1" disallow="pedestrian" speed="13.89" length="162.83" width="3.50" shape="405.82,127.46 395.45,115.29 383.87,103.77 371.39,93.25 358.08,83.80 344.04,75.47 329.36,68.33 314.14,62.42 298.49,57.78 282.51,54.44 266.32,52.43 265.15,52.38"/>
    </edge>
    <edge id="mse_xs" from="mse" to="xs" priority="2">
        <lane id="mse_xs_0" index="0" allow="pedestrian" speed="13.89" length="135.30" width="2.00" shape="400.30,144.50 265.00,144.50"/>
        <lane id="mse_xs_1" index="1" disallow="pedestrian" speed="13.89" length="135.30" width="3.50" shape="400.30,141.75 265.00,141.75"/>
    </edge>
    <edge id="msw_js" from="msw" to="js" priority="3" shape="82.97,140.00 92.58,126.63 103.27,114.10 114.95,102.48 127.54,91.87 140.97,82.33 155.13,73.93 169.94,66.72 185.29,60.76 201.08,56.08 217.20,52.71 233.54,50.68 250.00,50.00">
        <lane id="msw_js_0" index="0" allow="pedestrian" speed="13.89" length="168.50" width="2.00" shape="89.08,123.80 99.97,111.04 111.91,99.16 124.78,88.31 138.51,78.55 152.99,69.97 168.14,62.59 183.83,56.50 199.98,51.71 216.46,48.27 233.17,46.19 234.59,46.13"/>
        <lane id="msw_js_1" index="1" disallow="pedestrian" speed="13.89" length="168.50" width="3.50" shape="91.32,125.41 101.99,112.91 113.77,101.19 126.47,90.49 140.02,80.86 154.30,72.39 169.24,65.11 184.72,59.10 200.65,54.38 216.91,50.98 233.40,48.93 234.71,48.88"/>
    </edge>
    <edge id="msw_jw" from="msw" to="jw" priority="3" shape="82.97,140.00 74.40,154.26 67.06,169.18 60.97,184.67 56.20,200.60 52.76,216.88 50.69,233.38 50.00,250.00">
        <lane id="msw_jw_0" index="0" allow="pedestrian" speed="13.89" length="90.53" width="2.00" shape="82.13,150.13 78.35,156.42 71.18,171.00 65.23,186.14 60.56,201.71 57.20,217.63 55.18,233.75 55.13,234.96"/>
        <lane id="msw_jw_1" index="1" disallow="pedestrian" speed="13.89" length="90.53" width="3.50" shape="79.78,148.71 75.94,155.10 68.66,169.89 62.63,185.24 57.90,201.03 54.49,217.17 52.44,233.53 52.38,234.85"/>
    </edge>
    <edge id="msw_xs" from="msw" to="xs" priority="2">
        <lane id="msw_xs_0" index="0" allow="pedestrian" speed="13.89" length="135.30" width="2.00" shape="99.70,135.50 235.00,135.50"/>
        <lane id="msw_xs_1" index="1" disallow="pedestrian" speed="13.89" length="135.30" width="3.50" shape="99.70,138.25 235.00,138.25"/>
    </edge>
    <edge id="re_je" from="re" to="je" priority="2">
        <lane id="re_je_0" index="0" allow="pedestrian" speed="13.89" length="155.78" width="2.00" shape="282.34,242.00 438.12,242.00"/>
        <lane id="re_je_1" index="1" disallow="pedestrian" speed="13.89" length="155.78" width="3.50" shape="282.34,244.75 438.12,244.75"/>
        <lane id="re_je_2" index="2" disallow="pedestrian" speed="13.89" length="155.78" width="3.50" shape="282.34,248.25 438.12,248.25"/>
    </edge>
    <edge id="re_rn" from="re" to="rn" priority="4" shape="272.00,250.00 271.67,253.82 270.67,257.52 269.05,261.00 266.85,264.14 264.14,266.85 261.00,269.05 257.52,270.67 253.82,271.67 250.00,272.00">
        <lane id="re_rn_0" index="0" allow="pedestrian" speed="8.33" length="12.10" width="2.00" shape="273.83,263.76 271.08,267.69 267.69,271.08 263.76,273.83"/>
        <lane id="re_rn_1" index="1" disallow="pedestrian" speed="8.33" length="12.10" width="4.50" shape="270.18,263.31 268.58,265.59 265.59,268.58 263.31,270.18"/>
    </edge>
    <edge id="rn_rw" from="rn" to="rw" priority="4" shape="250.00,272.00 246.18,271.67 242.48,270.67 239.00,269.05 235.86,266.85 233.15,264.14 230.95,261.00 229.33,257.52 228.33,253.82 228.00,250.00">
        <lane id="rn_rw_0" index="0" allow="pedestrian" speed="8.33" length="12.10" width="2.00" shape="236.24,273.83 232.31,271.08 228.92,267.69 226.17,263.76"/>
        <lane id="rn_rw_1" index="1" disallow="pedestrian" speed="8.33" length="12.10" width="4.50" shape="236.69,270.18 234.41,268.58 231.42,265.59 229.82,263.31"/>
    </edge>
    <edge id="rn_xn" from="rn" to="xn" priority="2">
        <lane id="rn_xn_0" index="0" allow="pedestrian" speed="13.89" length="66.16" width="2.00" shape="258.00,282.34 258.00,348.50"/>
        <lane id="rn_xn_1" index="1" disallow="pedestrian" speed="13.89" length="66.16" width="3.50" shape="255.25,282.34 255.25,348.50"/>
        <lane id="rn_xn_2" index="2" disallow="pedestrian" speed="13.89" length="66.16" width="3.50" shape="251.75,282.34 251.75,348.50"/>
    </edge>
    <edge id="rs_re" from="rs" to="re" priority="4" shape="250.00,228.00 253.82,228.33 257.52,229.33 261.00,230.95 264.14,233.15 266.85,235.86 269.05,239.00 270.67,242.48 271.67,246.18 272.00,250.00">
        <lane id="rs_re_0" index="0" allow="pedestrian" speed="8.33" length="12.10" width="2.00" shape="263.76,226.17 267.69,228.92 271.08,232.31 273.83,236.24"/>
        <lane id="rs_re_1" index="1" disallow="pedestrian" speed="8.33" length="12.10" width="4.50" shape="263.31,229.82 265.59,231.42 268.58,234.41 270.18,236.69"/>
    </edge>
    <edge id="rs_xs" from="rs" to="xs" priority="2">
        <lane id="rs_xs_0" index="0" allow="pedestrian" speed="13.89" length="66.16" width="2.00" shape="242.00,217.66 242.00,151.50"/>
        <lane id="rs_xs_1" index="1" disallow="pedestrian" speed="13.89" length="66.16" width="3.50" shape="244.75,217.66 244.75,151.50"/>
        <lane id="rs_xs_2" index="2" disallow="pedestrian" speed="13.89" length="66.16" width="3.50" shape="248.25,217.66 248.25,151.50"/>
    </edge>
    <edge id="rw_jw" from="rw" to="jw" priority="2">
        <lane id="rw_jw_0" index="0" allow="pedestrian" speed="13.89" length="155.78" width="2.00" shape="217.66,258.00 61.88,258.00"/>
        <lane id="rw_jw_1" index="1" disallow="pedestrian" speed="13.89" length="155.78" width="3.50" shape="217.66,255.25 61.88,255.25"/>
        <lane id="rw_jw_2" index="2" disallow="pedestrian" speed="13.89" length="155.78" width="3.50" shape="217.66,251.75 61.88,251.75"/>
    </edge>
    <edge id="rw_rs" from="rw" to="rs" priority="4" shape="228.00,250.00 228.33,246.18 229.33,242.48 230.95,239.00 233.15,235.86 235.86,233.15 239.00,230.95 242.48,229.33 246.18,228.33 250.00,228.00">
        <lane id="rw_rs_0" index="0" allow="pedestrian" speed="8.33" length="12.10" width="2.00" shape="226.17,236.24 228.92,232.31 232.31,228.92 236.24,226.17"/>
        <lane id="rw_rs_1" index="1" disallow="pedestrian" speed="8.33" length="12.10" width="4.50" shape="229.82,236.69 231.42,234.41 234.41,231.42 236.69,229.82"/>
    </edge>
    <edge id="xn_jn" from="xn" to="jn" priority="1">
        <lane id="xn_jn_0" index="0" allow="pedestrian" speed="13.89" length="66.62" width="2.00" shape="258.00,371.50 258.00,438.12"/>
        <lane id="xn_jn_1" index="1" disallow="pedestrian" speed="13.89" length="66.62" width="3.50" shape="255.25,371.50 255.25,438.12"/>
        <lane id="xn_jn_2" index="2" disallow="pedestrian" speed="13.89" length="66.62" width="3.50" shape="251.75,371.50 251.75,438.12"/>
    </edge>
    <edge id="xn_mne" from="xn" to="mne" priority="2">
        <lane id="xn_mne_0" index="0" allow="pedestrian" speed="13.89" length="135.30" width="2.00" shape="265.00,355.50 400.30,355.50"/>
        <lane id="xn_mne_1" index="1" disallow="pedestrian" speed="13.89" length="135.30" width="3.50" shape="265.00,358.25 400.30,358.25"/>
    </edge>
    <edge id="xn_mnw" from="xn" to="mnw" priority="2">
        <lane id="xn_mnw_0" index="0" allow="pedestrian" speed="13.89" length="135.30" width="2.00" shape="235.00,364.50 99.70,364.50"/>
        <lane id="xn_mnw_1" index="1" disallow="pedestrian" speed="13.89" length="135.30" width="3.50" shape="235.00,361.75 99.70,361.75"/>
    </edge>
    <edge id="xn_rn" from="xn" to="rn" priority="2">
        <lane id="xn_rn_0" index="0" allow="pedestrian" speed="13.89" length="66.16" width="2.00" shape="242.00,348.50 242.00,282.34"/>
        <lane id="xn_rn_1" index="1" disallow="pedestrian" speed="13.89" length="66.16" width="3.50" shape="244.75,348.50 244.75,282.34"/>
        <lane id="xn_rn_2" index="2" disallow="pedestrian" speed="13.89" length="66.16" width="3.50" shape="248.25,348.50 248.25,282.34"/>
    </edge>
    <edge id="xs_js" from="xs" to="js" priority="2">
        <lane id="xs_js_0" index="0" allow="pedestrian" speed="13.89" length="66.62" width="2.00" shape="242.00,128.50 242.00,61.88"/>
        <lane id="xs_js_1" index="1" disallow="pedestrian" speed="13.89" length="66.62" width="3.50" shape="244.75,128.50 244.75,61.88"/>
        <lane id="xs_js_2" index="2" disallow="pedestrian" speed="13.89" length="66.62" width="3.50" shape="248.25,128.50 248.25,61.88"/>
    </edge>
    <edge id="xs_mse" from="xs" to="mse" priority="2">
        <lane id="xs_mse_0" index="0" allow="pedestrian" speed="13.89" length="135.30" width="2.00" shape="265.00,135.50 400.30,135.50"/>
        <lane id="xs_mse_1" index="1" disallow="pedestrian" speed="13.89" length="135.30" width="3.50" shape="265.00,138.25 400.30,138.25"/>
    </edge>
    <edge id="xs_msw" from="xs" to="msw" priority="2">
        <lane id="xs_msw_0" index="0" allow="pedestrian" speed="13.89" length="135.30" width="2.00" shape="235.00,144.50 99.70,144.50"/>
        <lane id="xs_msw_1" index="1" disallow="pedestrian" speed="13.89" length="135.30" width="3.50" shape="235.00,141.75 99.70,141.75"/>
    </edge>
    <edge id="xs_rs" from="xs" to="rs" priority="2">
        <lane id="xs_rs_0" index="0" allow="pedestrian" speed="13.89" length="66.16" width="2.00" shape="258.00,151.50 258.00,217.66"/>
        <lane id="xs_rs_1" index="1" disallow="pedestrian" speed="13.89" length="66.16" width="3.50" shape="255.25,151.50 255.25,217.66"/>
        <lane id="xs_rs_2" index="2" disallow="pedestrian" speed="13.89" length="66.16" width="3.50" shape="251.75,151.50 251.75,217.66"/>
    </edge>

    <tlLogic id="je" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="js" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="jw" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="xn" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
    </tlLogic>

    <junction id="je" type="traffic_light" x="450.00" y="250.00" incLanes="mse_je_0 mse_je_1 re_je_0 re_je_1 re_je_2 mne_je_0 mne_je_1 :je_w1_0 :je_w2_0 :je_w0_0" intLanes=":je_0_0 :je_6_0 :je_7_0 :je_8_0 :je_9_0 :je_5_0 :je_c0_0 :je_c1_0 :je_c2_0" shape="454.86,234.55 443.87,235.01 443.34,238.34 442.56,239.50 441.43,240.33 439.95,240.83 438.12,241.00 438.12,259.00 441.43,259.67 442.56,260.50 443.34,261.66 443.78,263.16 443.87,264.99 454.86,265.45" radius="6.00">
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
    <junction id="jn" type="priority_stop" x="250.00" y="450.00" incLanes="mne_jn_0 mne_jn_1 xn_jn_0 xn_jn_1 xn_jn_2 mnw_jn_0 mnw_jn_1 :jn_w1_0 :jn_w2_0 :jn_w0_0" intLanes=":jn_0_0 :jn_6_0 :jn_2_0 :jn_3_0 :jn_7_0 :jn_5_0 :jn_c0_0 :jn_c1_0 :jn_c2_0" shape="265.45,454.87 264.99,443.88 261.66,443.35 260.50,442.56 259.67,441.43 259.17,439.95 259.00,438.12 241.00,438.12 240.33,441.43 239.50,442.56 238.34,443.35 236.84,443.78 235.01,443.88 234.55,454.87" radius="6.00">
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
    <junction id="js" type="traffic_light" x="250.00" y="50.00" incLanes="xs_js_0 xs_js_1 xs_js_2 mse_js_0 mse_js_1 msw_js_0 msw_js_1 :js_w1_0 :js_w2_0 :js_w0_0" intLanes=":js_6_0 :js_7_0 :js_8_0 :js_3_0 :js_4_0 :js_9_0 :js_c0_0 :js_c1_0 :js_c2_0" shape="241.00,61.88 259.00,61.88 259.67,58.57 260.50,57.44 261.66,56.65 263.16,56.22 264.99,56.12 265.45,45.13 234.55,45.13 235.01,56.12 238.34,56.65 239.50,57.44 240.33,58.57 240.83,60.05" radius="6.00">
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
    <junction id="jw" type="traffic_light" x="50.00" y="250.00" incLanes="mnw_jw_0 mnw_jw_1 rw_jw_0 rw_jw_1 rw_jw_2 msw_jw_0 msw_jw_1 :jw_w1_0 :jw_w2_0 :jw_w0_0" intLanes=":jw_0_0 :jw_6_0 :jw_7_0 :jw_8_0 :jw_9_0 :jw_5_0 :jw_c0_0 :jw_c1_0 :jw_c2_0" shape="45.14,265.45 56.13,264.99 56.66,261.66 57.44,260.50 58.57,259.67 60.05,259.17 61.88,259.00 61.88,241.00 58.57,240.33 57.44,239.50 56.66,238.34 56.22,236.84 56.13,235.01 45.14,234.55" radius="6.00">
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
    <junction id="mne" type="priority_stop" x="417.03" y="360.00" incLanes="je_mne_0 je_mne_1 xn_mne_0 xn_mne_1 jn_mne_0 jn_mne_1 :mne_w1_0 :mne_w2_0 :mne_w0_0" intLanes=":mne_0_0 :mne_6_0 :mne_2_0 :mne_3_0 :mne_7_0 :mne_5_0 :mne_c0_0 :mne_c1_0 :mne_c2_0" shape="426.44,355.02 417.01,349.36 415.69,350.93 413.78,352.21 411.29,353.21 408.21,353.93 404.55,354.36 400.30,354.50 400.30,365.50 403.51,366.04 404.22,366.71 404.33,367.65 403.85,368.87 402.77,370.35 411.73,376.79 415.33,372.47 417.84,369.19 419.75,366.37 421.52,363.44 423.59,359.85" radius="6.00">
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
    <junction id="mnw" type="priority_stop" x="82.97" y="360.00" incLanes="jn_mnw_0 jn_mnw_1 xn_mnw_0 xn_mnw_1 jw_mnw_0 jw_mnw_1 :mnw_w1_0 :mnw_w2_0 :mnw_w0_0" intLanes=":mnw_0_0 :mnw_6_0 :mnw_2_0 :mnw_3_0 :mnw_7_0 :mnw_5_0 :mnw_c0_0 :mnw_c1_0 :mnw_c2_0" shape="88.27,376.79 97.23,370.35 95.67,367.65 95.78,366.71 96.49,366.04 97.79,365.63 99.70,365.50 99.70,354.50 95.45,354.36 91.79,353.93 88.71,353.21 86.22,352.21 84.31,350.93 82.99,349.36 73.56,355.02 76.41,359.85 78.48,363.44 80.25,366.37 82.16,369.19 84.67,372.47" radius="6.00">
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
    <junction id="mse" type="priority_stop" x="417.03" y="140.00" incLanes="je_mse_0 je_mse_1 js_mse_0 js_mse_1 xs_mse_0 xs_mse_1 :mse_w1_0 :mse_w2_0 :mse_w0_0" intLanes=":mse_6_0 :mse_1_0 :mse_2_0 :mse_7_0 :mse_4_0 :mse_5_0 :mse_c0_0 :mse_c1_0 :mse_c2_0" shape="417.01,150.64 426.44,144.98 423.59,140.15 421.52,136.56 419.75,133.63 417.84,130.81 415.33,127.53 411.73,123.21 402.77,129.65 404.33,132.35 404.22,133.29 403.51,133.96 402.21,134.37 400.30,134.50 400.30,145.50 404.55,145.64 408.21,146.07 411.29,146.79 413.78,147.79 415.69,149.07" radius="6.00">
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
    <junction id="msw" type="priority_stop" x="82.97" y="140.00" incLanes="xs_msw_0 xs_msw_1 js_msw_0 js_msw_1 jw_msw_0 jw_msw_1 :msw_w1_0 :msw_w2_0 :msw_w0_0" intLanes=":msw_0_0 :msw_1_0 :msw_6_0 :msw_3_0 :msw_4_0 :msw_7_0 :msw_c0_0 :msw_c1_0 :msw_c2_0" shape="99.70,145.50 99.70,134.50 96.49,133.96 95.78,133.29 95.67,132.35 96.15,131.13 97.23,129.65 88.27,123.21 84.67,127.53 82.16,130.81 80.25,133.63 78.48,136.56 76.41,140.15 73.56,144.98 82.99,150.64 84.31,149.07 86.22,147.79 88.71,146.79 91.79,146.07 95.45,145.64" radius="6.00">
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
    <junction id="re" type="priority" x="272.00" y="250.00" incLanes="je_re_0 je_re_1 je_re_2 rs_re_0 rs_re_1 :re_w1_0" intLanes=":re_0_0 :re_4_0 :re_4_1 :re_3_0 :re_c0_0" shape="282.34,259.00 282.34,241.00 279.21,240.46 277.88,239.78 276.72,238.83 275.72,237.61 274.88,236.11 267.65,237.01 270.18,241.34 271.70,245.67 272.20,250.00 271.70,254.33 270.18,258.66 267.65,262.99 274.88,263.89 276.72,261.17 277.88,260.22 279.21,259.54 280.69,259.14" radius="5.34">
        <request index="0" response="01000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00001" foes="00111" cont="0"/>
    </junction>
    <junction id="rn" type="priority" x="250.00" y="272.00" incLanes="xn_rn_0 xn_rn_1 xn_rn_2 re_rn_0 re_rn_1 :rn_w1_0" intLanes=":rn_0_0 :rn_4_0 :rn_4_1 :rn_3_0 :rn_c0_0" shape="241.00,282.34 259.00,282.34 259.54,279.21 260.22,277.88 261.17,276.72 262.39,275.72 263.89,274.88 262.99,267.65 258.66,270.18 254.33,271.70 250.00,272.20 245.67,271.70 241.34,270.18 237.01,267.65 236.11,274.88 238.83,276.72 239.78,277.88 240.46,279.21 240.86,280.69" radius="5.34">
        <request index="0" response="01000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00001" foes="00111" cont="0"/>
    </junction>
    <junction id="rs" type="priority" x="250.00" y="228.00" incLanes="xs_rs_0 xs_rs_1 xs_rs_2 rw_rs_0 rw_rs_1 :rs_w1_0" intLanes=":rs_0_0 :rs_4_0 :rs_4_1 :rs_3_0 :rs_c0_0" shape="262.99,232.35 263.89,225.12 261.17,223.28 260.22,222.12 259.54,220.79 259.14,219.31 259.00,217.66 241.00,217.66 240.46,220.79 239.78,222.12 238.83,223.28 237.61,224.28 236.11,225.12 237.01,232.35 241.34,229.82 245.67,228.30 250.00,227.80 254.33,228.30 258.66,229.82" radius="5.34">
        <request index="0" response="01000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00001" foes="00111" cont="0"/>
    </junction>
    <junction id="rw" type="priority" x="228.00" y="250.00" incLanes="rn_rw_0 rn_rw_1 jw_rw_0 jw_rw_1 jw_rw_2 :rw_w0_0" intLanes=":rw_4_0 :rw_4_1 :rw_2_0 :rw_3_0 :rw_c0_0" shape="225.12,263.89 232.35,262.99 229.82,258.66 228.30,254.33 227.80,250.00 228.30,245.67 229.82,241.34 232.35,237.01 225.12,236.11 223.28,238.83 222.12,239.78 220.79,240.46 219.31,240.86 217.66,241.00 217.66,259.00 220.79,259.54 222.12,260.22 223.28,261.17 224.28,262.39" radius="5.34">
        <request index="0" response="10000" foes="10000" cont="1"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="00000" foes="01000" cont="0"/>
        <request index="3" response="00100" foes="10100" cont="0"/>
        <request index="4" response="01000" foes="01011" cont="0"/>
    </junction>
    <junction id="xn" type="traffic_light" x="250.00" y="360.00" incLanes="jn_xn_0 jn_xn_1 jn_xn_2 mne_xn_0 mne_xn_1 rn_xn_0 rn_xn_1 rn_xn_2 mnw_xn_0 mnw_xn_1 :xn_w1_0 :xn_w2_0 :xn_w3_0 :xn_w0_0" intLanes=":xn_14_0 :xn_1_0 :xn_1_1 :xn_15_0 :xn_16_0 :xn_5_0 :xn_17_0 :xn_18_0 :xn_8_0 :xn_8_1 :xn_19_0 :xn_20_0 :xn_12_0 :xn_21_0 :xn_c0_0 :xn_c1_0 :xn_c2_0 :xn_c3_0" shape="241.00,371.50 259.00,371.50 259.67,368.17 260.50,367.00 261.67,366.17 263.17,365.67 265.00,365.50 265.00,354.50 261.67,353.83 260.50,353.00 259.67,351.83 259.17,350.33 259.00,348.50 241.00,348.50 240.33,351.83 239.50,353.00 238.33,353.83 236.83,354.33 235.00,354.50 235.00,365.50 238.33,366.17 239.50,367.00 240.33,368.17 240.83,369.67" radius="6.00">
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
    <junction id="xs" type="allway_stop" x="250.00" y="140.00" incLanes="rs_xs_0 rs_xs_1 rs_xs_2 mse_xs_0 mse_xs_1 js_xs_0 js_xs_1 js_xs_2 msw_xs_0 msw_xs_1 :xs_w1_0 :xs_w2_0 :xs_w3_0 :xs_w0_0" intLanes=":xs_0_0 :xs_1_0 :xs_1_1 :xs_3_0 :xs_4_0 :xs_5_0 :xs_6_0 :xs_7_0 :xs_8_0 :xs_8_1 :xs_10_0 :xs_11_0 :xs_12_0 :xs_13_0 :xs_c0_0 :xs_c1_0 :xs_c2_0 :xs_c3_0" shape="241.00,151.50 259.00,151.50 259.67,148.17 260.50,147.00 261.67,146.17 263.17,145.67 265.00,145.50 265.00,134.50 261.67,133.83 260.50,133.00 259.67,131.83 259.17,130.33 259.00,128.50 241.00,128.50 240.33,131.83 239.50,133.00 238.33,133.83 236.83,134.33 235.00,134.50 235.00,145.50 238.33,146.17 239.50,147.00 240.33,148.17 240.83,149.67" radius="6.00">
        <request index="0"  response="100000010000100000" foes="100100010000100000" cont="0"/>
        <request index="1"  response="000011110001100000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="000011110001100000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001011001111100000" foes="001111001111100000" cont="0"/>
        <request index="4"  response="000100001100000000" foes="001100001100000000" cont="0"/>
        <request index="5"  response="000010011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="010001011100001110" foes="011001011100001110" cont="0"/>
        <request index="7"  response="001001000000001000" foes="011001000000001000" cont="0"/>
        <request index="8"  response="000011000001111000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="000011000001111000" foes="010111000001111000" cont="0"/>
        <request index="10" response="100011000001100111" foes="110011000001100111" cont="0"/>
        <request index="11" response="010000000000000110" foes="110000000000000110" cont="0"/>
        <request index="12" response="000000011111001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="000100011100101110" foes="100100011100101110" cont="0"/>
        <request index="14" response="000000001100001111" foes="000010001100011111" cont="0"/>
        <request index="15" response="000001000001110000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000011110000110" foes="000000111111000110" cont="0"/>
        <request index="17" response="000011100000100000" foes="000011110000100001" cont="0"/>
    </junction>

    <junction id=":je_6_0" type="internal" x="450.32" y="242.73" incLanes=":je_1_0 mne_je_1" intLanes=":je_3_0 :je_5_0 :je_c0_0 :je_c1_0"/>
    <junction id=":je_7_0" type="internal" x="447.21" y="238.87" incLanes=":je_2_0" intLanes=":je_5_0 :je_c0_0 :je_c1_0"/>
    <junction id=":je_8_0" type="internal" x="450.82" y="261.28" incLanes=":je_3_0" intLanes=":je_0_0 :je_1_0 :je_5_0 :je_c1_0 :je_c2_0"/>
    <junction id=":je_9_0" type="internal" x="442.12" y="255.82" incLanes=":je_4_0" intLanes=":je_c1_0 :je_c2_0"/>
    <junction id=":jn_6_0" type="internal" x="257.27" y="450.32" incLanes=":jn_1_0 mnw_jn_1" intLanes=":jn_3_0 :jn_5_0 :jn_c0_0 :jn_c1_0"/>
    <junction id=":jn_7_0" type="internal" x="244.18" y="442.12" incLanes=":jn_4_0" intLanes=":jn_c1_0 :jn_c2_0"/>
    <junction id=":js_6_0" type="internal" x="238.87" y="52.79" incLanes=":js_0_0" intLanes=":js_3_0 :js_c0_0 :js_c2_0"/>
    <junction id=":js_7_0" type="internal" x="261.28" y="49.18" incLanes=":js_1_0" intLanes=":js_3_0 :js_4_0 :js_5_0 :js_c0_0 :js_c1_0"/>
    <junction id=":js_8_0" type="internal" x="255.82" y="57.88" incLanes=":js_2_0" intLanes=":js_c0_0 :js_c1_0"/>
    <junction id=":js_9_0" type="internal" x="242.73" y="49.68" incLanes=":js_5_0 mse_js_1" intLanes=":js_1_0 :js_3_0 :js_c0_0 :js_c2_0"/>
    <junction id=":jw_6_0" type="internal" x="49.68" y="257.27" incLanes=":jw_1_0 msw_jw_1" intLanes=":jw_3_0 :jw_5_0 :jw_c0_0 :jw_c1_0"/>
    <junction id=":jw_7_0" type="internal" x="52.79" y="261.13" incLanes=":jw_2_0" intLanes=":jw_5_0 :jw_c0_0 :jw_c1_0"/>
    <junction id=":jw_8_0" type="internal" x="49.18" y="238.72" incLanes=":jw_3_0" intLanes=":jw_0_0 :jw_1_0 :jw_5_0 :jw_c1_0 :jw_c2_0"/>
    <junction id=":jw_9_0" type="internal" x="57.88" y="244.18" incLanes=":jw_4_0" intLanes=":jw_c1_0 :jw_c2_0"/>
    <junction id=":mne_6_0" type="internal" x="420.17" y="356.51" incLanes=":mne_1_0 jn_mne_1" intLanes=":mne_3_0 :mne_4_0 :mne_5_0 :mne_c0_0 :mne_c1_0"/>
    <junction id=":mne_7_0" type="internal" x="404.30" y="362.21" incLanes=":mne_4_0" intLanes=":mne_1_0 :mne_c1_0 :mne_c2_0"/>
    <junction id=":mnw_6_0" type="internal" x="89.44" y="370.84" incLanes=":mnw_1_0 jw_mnw_1" intLanes=":mnw_3_0 :mnw_4_0 :mnw_5_0 :mnw_c0_0 :mnw_c1_0"/>
    <junction id=":mnw_7_0" type="internal" x="95.70" y="358.01" incLanes=":mnw_4_0" intLanes=":mnw_1_0 :mnw_c1_0 :mnw_c2_0"/>
    <junction id=":mse_6_0" type="internal" x="404.30" y="141.99" incLanes=":mse_0_0" intLanes=":mse_3_0 :mse_c0_0 :mse_c2_0"/>
    <junction id=":mse_7_0" type="internal" x="410.56" y="129.16" incLanes=":mse_3_0 je_mse_1" intLanes=":mse_0_0 :mse_1_0 :mse_5_0 :mse_c1_0 :mse_c2_0"/>
    <junction id=":msw_6_0" type="internal" x="95.70" y="137.79" incLanes=":msw_2_0" intLanes=":msw_5_0 :msw_c0_0 :msw_c1_0"/>
    <junction id=":msw_7_0" type="internal" x="79.83" y="143.49" incLanes=":msw_5_0 js_msw_1" intLanes=":msw_1_0 :msw_2_0 :msw_3_0 :msw_c0_0 :msw_c2_0"/>
    <junction id=":re_4_0" type="internal" x="278.34" y="243.86" incLanes=":re_1_0" intLanes=":re_c0_0"/>
    <junction id=":re_4_1" type="internal" x="278.34" y="246.19" incLanes=":re_1_1" intLanes=":re_c0_0"/>
    <junction id=":rn_4_0" type="internal" x="256.14" y="278.34" incLanes=":rn_1_0" intLanes=":rn_c0_0"/>
    <junction id=":rn_4_1" type="internal" x="253.81" y="278.34" incLanes=":rn_1_1" intLanes=":rn_c0_0"/>
    <junction id=":rs_4_0" type="internal" x="243.86" y="221.66" incLanes=":rs_1_0" intLanes=":rs_c0_0"/>
    <junction id=":rs_4_1" type="internal" x="246.19" y="221.66" incLanes=":rs_1_1" intLanes=":rs_c0_0"/>
    <junction id=":rw_4_0" type="internal" x="221.66" y="256.14" incLanes=":rw_0_0" intLanes=":rw_c0_0"/>
    <junction id=":rw_4_1" type="internal" x="221.66" y="253.81" incLanes=":rw_0_1" intLanes=":rw_c0_0"/>
    <junction id=":xn_14_0" type="internal" x="239.00" y="362.32" incLanes=":xn_0_0" intLanes=":xn_5_0 :xn_10_0 :xn_c0_0 :xn_c3_0"/>
    <junction id=":xn_15_0" type="internal" x="249.11" y="366.71" incLanes=":xn_3_0 rn_xn_1 rn_xn_2" intLanes=":xn_5_0 :xn_6_0 :xn_7_0 :xn_8_0 :xn_8_1 :xn_12_0 :xn_13_0 :xn_c0_0 :xn_c1_0"/>
    <junction id=":xn_16_0" type="internal" x="255.82" y="367.50" incLanes=":xn_4_0" intLanes=":xn_8_0 :xn_8_1 :xn_13_0 :xn_c0_0 :xn_c1_0"/>
    <junction id=":xn_17_0" type="internal" x="257.67" y="360.92" incLanes=":xn_6_0 mnw_xn_1" intLanes=":xn_1_0 :xn_1_1 :xn_3_0 :xn_8_0 :xn_8_1 :xn_10_0 :xn_11_0 :xn_12_0 :xn_c1_0 :xn_c2_0"/>
    <junction id=":xn_18_0" type="internal" x="261.00" y="357.68" incLanes=":xn_7_0" intLanes=":xn_3_0 :xn_12_0 :xn_c1_0 :xn_c2_0"/>
    <junction id=":xn_19_0" type="internal" x="250.89" y="353.29" incLanes=":xn_10_0 jn_xn_1 jn_xn_2" intLanes=":xn_0_0 :xn_1_0 :xn_1_1 :xn_5_0 :xn_6_0 :xn_12_0 :xn_13_0 :xn_c2_0 :xn_c3_0"/>
    <junction id=":xn_20_0" type="internal" x="244.18" y="352.50" incLanes=":xn_11_0" intLanes=":xn_1_0 :xn_1_1 :xn_6_0 :xn_c2_0 :xn_c3_0"/>
    <junction id=":xn_21_0" type="internal" x="242.33" y="359.08" incLanes=":xn_13_0 mne_xn_1" intLanes=":xn_1_0 :xn_1_1 :xn_3_0 :xn_4_0 :xn_5_0 :xn_8_0 :xn_8_1 :xn_10_0 :xn_c0_0 :xn_c3_0"/>

    <connection from="je_mne" to="mne_jn" fromLane="1" toLane="1" via=":mne_0_0" dir="s" state="M"/>
    <connection from="je_mne" to="mne_xn" fromLane="1" toLane="1" via=":mne_1_0" dir="l" state="m"/>
    <connection from="je_mse" to="mse_xs" fromLane="1" toLane="1" via=":mse_0_0" dir="r" state="m"/>
    <connection from="je_mse" to="mse_js" fromLane="1" toLane="1" via=":mse_1_0" dir="s" state="M"/>
    <connection from="je_re" to="re_rn" fromLane="1" toLane="1" via=":re_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="jn_mne" to="mne_xn" fromLane="1" toLane="1" via=":mne_4_0" dir="r" state="m"/>
    <connection from="jn_mne" to="mne_je" fromLane="1" toLane="1" via=":mne_5_0" dir="s" state="M"/>
    <connection from="jn_mnw" to="mnw_jw" fromLane="1" toLane="1" via=":mnw_0_0" dir="s" state="M"/>
    <connection from="jn_mnw" to="mnw_xn" fromLane="1" toLane="1" via=":mnw_1_0" dir="l" state="m"/>
    <connection from="jn_xn" to="xn_mnw" fromLane="1" toLane="1" via=":xn_0_0" tl="xn" linkIndex="0" dir="r" state="o"/>
    <connection from="jn_xn" to="xn_rn" fromLane="1" toLane="1" via=":xn_1_0" tl="xn" linkIndex="1" dir="s" state="o"/>
    <connection from="jn_xn" to="xn_rn" fromLane="2" toLane="2" via=":xn_1_1" tl="xn" linkIndex="2" dir="s" state="o"/>
    <connection from="jn_xn" to="xn_mne" fromLane="2" toLane="1" via=":xn_3_0" tl="xn" linkIndex="3" dir="l" state="o"/>
    <connection from="js_mse" to="mse_je" fromLane="1" toLane="1" via=":mse_2_0" dir="s" state="M"/>
    <connection from="js_mse" to="mse_xs" fromLane="1" toLane="1" via=":mse_3_0" dir="l" state="m"/>
    <connection from="js_msw" to="msw_xs" fromLane="1" toLane="1" via=":msw_2_0" dir="r" state="m"/>
    <connection from="js_msw" to="msw_jw" fromLane="1" toLane="1" via=":msw_3_0" dir="s" state="M"/>
    <connection from="js_xs" to="xs_mse" fromLane="1" toLane="1" via=":xs_7_0" dir="r" state="w"/>
    <connection from="js_xs" to="xs_rs" fromLane="1" toLane="1" via=":xs_8_0" dir="s" state="w"/>
    <connection from="js_xs" to="xs_rs" fromLane="2" toLane="2" via=":xs_8_1" dir="s" state="w"/>
    <connection from="js_xs" to="xs_msw" fromLane="2" toLane="1" via=":xs_10_0" dir="l" state="w"/>
    <connection from="jw_mnw" to="mnw_xn" fromLane="1" toLane="1" via=":mnw_4_0" dir="r" state="m"/>
    <connection from="jw_mnw" to="mnw_jn" fromLane="1" toLane="1" via=":mnw_5_0" dir="s" state="M"/>
    <connection from="jw_msw" to="msw_js" fromLane="1" toLane="1" via=":msw_4_0" dir="s" state="M"/>
    <connection from="jw_msw" to="msw_xs" fromLane="1" toLane="1" via=":msw_5_0" dir="l" state="m"/>
    <connection from="jw_rw" to="rw_rs" fromLane="1" toLane="1" via=":rw_3_0" dir="r" state="m" visibility="9.00"/>
    <connection from="mne_je" to="je_re" fromLane="1" toLane="1" via=":je_4_0" tl="je" linkIndex="4" dir="r" state="o"/>
    <connection from="mne_je" to="je_mse" fromLane="1" toLane="1" via=":je_5_0" tl="je" linkIndex="5" dir="s" state="o"/>
    <connection from="mne_jn" to="jn_mnw" fromLane="1" toLane="1" via=":jn_0_0" dir="s" state="M"/>
    <connection from="mne_jn" to="jn_xn" fromLane="1" toLane="2" via=":jn_1_0" dir="l" state="m"/>
    <connection from="mne_xn" to="xn_jn" fromLane="1" toLane="1" via=":xn_4_0" tl="xn" linkIndex="4" dir="r" state="o"/>
    <connection from="mne_xn" to="xn_mnw" fromLane="1" toLane="1" via=":xn_5_0" tl="xn" linkIndex="5" dir="s" state="o"/>
    <connection from="mne_xn" to="xn_rn" fromLane="1" toLane="2" via=":xn_6_0" tl="xn" linkIndex="6" dir="l" state="o"/>
    <connection from="mnw_jn" to="jn_xn" fromLane="1" toLane="1" via=":jn_4_0" dir="r" state="m"/>
    <connection from="mnw_jn" to="jn_mne" fromLane="1" toLane="1" via=":jn_5_0" dir="s" state="M"/>
    <connection from="mnw_jw" to="jw_msw" fromLane="1" toLane="1" via=":jw_0_0" tl="jw" linkIndex="0" dir="s" state="o"/>
    <connection from="mnw_jw" to="jw_rw" fromLane="1" toLane="2" via=":jw_1_0" tl="jw" linkIndex="1" dir="l" state="o"/>
    <connection from="mnw_xn" to="xn_rn" fromLane="1" toLane="1" via=":xn_11_0" tl="xn" linkIndex="11" dir="r" state="o"/>
    <connection from="mnw_xn" to="xn_mne" fromLane="1" toLane="1" via=":xn_12_0" tl="xn" linkIndex="12" dir="s" state="o"/>
    <connection from="mnw_xn" to="xn_jn" fromLane="1" toLane="2" via=":xn_13_0" tl="xn" linkIndex="13" dir="l" state="o"/>
    <connection from="mse_je" to="je_mne" fromLane="1" toLane="1" via=":je_0_0" tl="je" linkIndex="0" dir="s" state="o"/>
    <connection from="mse_je" to="je_re" fromLane="1" toLane="2" via=":je_1_0" tl="je" linkIndex="1" dir="l" state="o"/>
    <connection from="mse_js" to="js_xs" fromLane="1" toLane="1" via=":js_2_0" tl="js" linkIndex="2" dir="r" state="o"/>
    <connection from="mse_js" to="js_msw" fromLane="1" toLane="1" via=":js_3_0" tl="js" linkIndex="3" dir="s" state="o"/>
    <connection from="mse_xs" to="xs_rs" fromLane="1" toLane="1" via=":xs_4_0" dir="r" state="w"/>
    <connection from="mse_xs" to="xs_msw" fromLane="1" toLane="1" via=":xs_5_0" dir="s" state="w"/>
    <connection from="mse_xs" to="xs_js" fromLane="1" toLane="2" via=":xs_6_0" dir="l" state="w"/>
    <connection from="msw_js" to="js_mse" fromLane="1" toLane="1" via=":js_4_0" tl="js" linkIndex="4" dir="s" state="o"/>
    <connection from="msw_js" to="js_xs" fromLane="1" toLane="2" via=":js_5_0" tl="js" linkIndex="5" dir="l" state="o"/>
    <connection from="msw_jw" to="jw_rw" fromLane="1" toLane="1" via=":jw_4_0" tl="jw" linkIndex="4" dir="r" state="o"/>
    <connection from="msw_jw" to="jw_mnw" fromLane="1" toLane="1" via=":jw_5_0" tl="jw" linkIndex="5" dir="s" state="o"/>
    <connection from="msw_xs" to="xs_js" fromLane="1" toLane="1" via=":xs_11_0" dir="r" state="w"/>
    <connection from="msw_xs" to="xs_mse" fromLane="1" toLane="1" via=":xs_12_0" dir="s" state="w"/>
    <connection from="msw_xs" to="xs_rs" fromLane="1" toLane="2" via=":xs_13_0" dir="l" state="w"/>
    <connection from="re_je" to="je_mse" fromLane="1" toLane="1" via=":je_2_0" tl="je" linkIndex="2" dir="r" state="o"/>
    <connection from="re_je" to="je_mne" fromLane="2" toLane="1" via=":je_3_0" tl="je" linkIndex="3" dir="l" state="o"/>
    <connection from="re_rn" to="rn_xn" fromLane="1" toLane="1" via=":rn_1_0" dir="r" state="m"/>
    <connection from="re_rn" to="rn_xn" fromLane="1" toLane="2" via=":rn_1_1" dir="r" state="m"/>
    <connection from="re_rn" to="rn_rw" fromLane="1" toLane="1" via=":rn_3_0" dir="s" state="M"/>
    <connection from="rn_rw" to="rw_jw" fromLane="1" toLane="1" via=":rw_0_0" dir="r" state="m"/>
    <connection from="rn_rw" to="rw_jw" fromLane="1" toLane="2" via=":rw_0_1" dir="r" state="m"/>
    <connection from="rn_rw" to="rw_rs" fromLane="1" toLane="1" via=":rw_2_0" dir="s" state="M"/>
    <connection from="rn_xn" to="xn_mne" fromLane="1" toLane="1" via=":xn_7_0" tl="xn" linkIndex="7" dir="r" state="o"/>
    <connection from="rn_xn" to="xn_jn" fromLane="1" toLane="1" via=":xn_8_0" tl="xn" linkIndex="8" dir="s" state="o"/>
    <connection from="rn_xn" to="xn_jn" fromLane="2" toLane="2" via=":xn_8_1" tl="xn" linkIndex="9" dir="s" state="o"/>
    <connection from="rn_xn" to="xn_mnw" fromLane="2" toLane="1" via=":xn_10_0" tl="xn" linkIndex="10" dir="l" state="o"/>
    <connection from="rs_re" to="re_je" fromLane="1" toLane="1" via=":re_1_0" dir="r" state="m"/>
    <connection from="rs_re" to="re_je" fromLane="1" toLane="2" via=":re_1_1" dir="r" state="m"/>
    <connection from="rs_re" to="re_rn" fromLane="1" toLane="1" via=":re_3_0" dir="s" state="M"/>
    <connection from="rs_xs" to="xs_msw" fromLane="1" toLane="1" via=":xs_0_0" dir="r" state="w"/>
    <connection from="rs_xs" to="xs_js" fromLane="1" toLane="1" via=":xs_1_0" dir="s" state="w"/>
    <connection from="rs_xs" to="xs_js" fromLane="2" toLane="2" via=":xs_1_1" dir="s" state="w"/>
    <connection from="rs_xs" to="xs_mse" fromLane="2" toLane="1" via=":xs_3_0" dir="l" state="w"/>
    <connection from="rw_jw" to="jw_mnw" fromLane="1" toLane="1" via=":jw_2_0" tl="jw" linkIndex="2" dir="r" state="o"/>
    <connection from="rw_jw" to="jw_msw" fromLane="2" toLane="1" via=":jw_3_0" tl="jw" linkIndex="3" dir="l" state="o"/>
    <connection from="rw_rs" to="rs_xs" fromLane="1" toLane="1" via=":rs_1_0" dir="r" state="m"/>
    <connection from="rw_rs" to="rs_xs" fromLane="1" toLane="2" via=":rs_1_1" dir="r" state="m"/>
    <connection from="rw_rs" to="rs_re" fromLane="1" toLane="1" via=":rs_3_0" dir="s" state="M"/>
    <connection from="xn_jn" to="jn_mne" fromLane="1" toLane="1" via=":jn_2_0" dir="r" state="s"/>
    <connection from="xn_jn" to="jn_mnw" fromLane="2" toLane="1" via=":jn_3_0" dir="l" state="s"/>
    <connection from="xn_mne" to="mne_je" fromLane="1" toLane="1" via=":mne_2_0" dir="r" state="s"/>
    <connection from="xn_mne" to="mne_jn" fromLane="1" toLane="1" via=":mne_3_0" dir="l" state="s"/>
    <connection from="xn_mnw" to="mnw_jn" fromLane="1" toLane="1" via=":mnw_2_0" dir="r" state="s"/>
    <connection from="xn_mnw" to="mnw_jw" fromLane="1" toLane="1" via=":mnw_3_0" dir="l" state="s"/>
    <connection from="xn_rn" to="rn_rw" fromLane="1" toLane="1" via=":rn_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="xs_js" to="js_msw" fromLane="1" toLane="1" via=":js_0_0" tl="js" linkIndex="0" dir="r" state="o"/>
    <connection from="xs_js" to="js_mse" fromLane="2" toLane="1" via=":js_1_0" tl="js" linkIndex="1" dir="l" state="o"/>
    <connection from="xs_mse" to="mse_js" fromLane="1" toLane="1" via=":mse_4_0" dir="r" state="s"/>
    <connection from="xs_mse" to="mse_je" fromLane="1" toLane="1" via=":mse_5_0" dir="l" state="s"/>
    <connection from="xs_msw" to="msw_jw" fromLane="1" toLane="1" via=":msw_0_0" dir="r" state="s"/>
    <connection from="xs_msw" to="msw_js" fromLane="1" toLane="1" via=":msw_1_0" dir="l" state="s"/>
    <connection from="xs_rs" to="rs_re" fromLane="1" toLane="1" via=":rs_0_0" dir="r" state="m" visibility="9.00"/>

    <connection from=":je_0" to="je_mne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":je_1" to="je_re" fromLane="0" toLane="2" via=":je_6_0" dir="l" state="m"/>
    <connection from=":je_6" to="je_re" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":je_2" to="je_mse" fromLane="0" toLane="1" via=":je_7_0" dir="r" state="m"/>
    <connection from=":je_7" to="je_mse" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":je_3" to="je_mne" fromLane="0" toLane="1" via=":je_8_0" dir="l" state="m"/>
    <connection from=":je_8" to="je_mne" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":je_4" to="je_re" fromLane="0" toLane="1" via=":je_9_0" dir="r" state="m"/>
    <connection from=":je_9" to="je_re" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":je_5" to="je_mse" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":jn_0" to="jn_mnw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":jn_1" to="jn_xn" fromLane="0" toLane="2" via=":jn_6_0" dir="l" state="m"/>
    <connection from=":jn_6" to="jn_xn" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":jn_2" to="jn_mne" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":jn_3" to="jn_mnw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":jn_4" to="jn_xn" fromLane="0" toLane="1" via=":jn_7_0" dir="r" state="m"/>
    <connection from=":jn_7" to="jn_xn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":jn_5" to="jn_mne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":js_0" to="js_msw" fromLane="0" toLane="1" via=":js_6_0" dir="r" state="m"/>
    <connection from=":js_6" to="js_msw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":js_1" to="js_mse" fromLane="0" toLane="1" via=":js_7_0" dir="l" state="m"/>
    <connection from=":js_7" to="js_mse" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":js_2" to="js_xs" fromLane="0" toLane="1" via=":js_8_0" dir="r" state="m"/>
    <connection from=":js_8" to="js_xs" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":js_3" to="js_msw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":js_4" to="js_mse" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":js_5" to="js_xs" fromLane="0" toLane="2" via=":js_9_0" dir="l" state="m"/>
    <connection from=":js_9" to="js_xs" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":jw_0" to="jw_msw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":jw_1" to="jw_rw" fromLane="0" toLane="2" via=":jw_6_0" dir="l" state="m"/>
    <connection from=":jw_6" to="jw_rw" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":jw_2" to="jw_mnw" fromLane="0" toLane="1" via=":jw_7_0" dir="r" state="m"/>
    <connection from=":jw_7" to="jw_mnw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":jw_3" to="jw_msw" fromLane="0" toLane="1" via=":jw_8_0" dir="l" state="m"/>
    <connection from=":jw_8" to="jw_msw" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":jw_4" to="jw_rw" fromLane="0" toLane="1" via=":jw_9_0" dir="r" state="m"/>
    <connection from=":jw_9" to="jw_rw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":jw_5" to="jw_mnw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mne_0" to="mne_jn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mne_1" to="mne_xn" fromLane="0" toLane="1" via=":mne_6_0" dir="l" state="m"/>
    <connection from=":mne_6" to="mne_xn" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":mne_2" to="mne_je" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":mne_3" to="mne_jn" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":mne_4" to="mne_xn" fromLane="0" toLane="1" via=":mne_7_0" dir="r" state="m"/>
    <connection from=":mne_7" to="mne_xn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":mne_5" to="mne_je" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mnw_0" to="mnw_jw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mnw_1" to="mnw_xn" fromLane="0" toLane="1" via=":mnw_6_0" dir="l" state="m"/>
    <connection from=":mnw_6" to="mnw_xn" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":mnw_2" to="mnw_jn" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":mnw_3" to="mnw_jw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":mnw_4" to="mnw_xn" fromLane="0" toLane="1" via=":mnw_7_0" dir="r" state="m"/>
    <connection from=":mnw_7" to="mnw_xn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":mnw_5" to="mnw_jn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mse_0" to="mse_xs" fromLane="0" toLane="1" via=":mse_6_0" dir="r" state="m"/>
    <connection from=":mse_6" to="mse_xs" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":mse_1" to="mse_js" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mse_2" to="mse_je" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mse_3" to="mse_xs" fromLane="0" toLane="1" via=":mse_7_0" dir="l" state="m"/>
    <connection from=":mse_7" to="mse_xs" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":mse_4" to="mse_js" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":mse_5" to="mse_je" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":msw_0" to="msw_jw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":msw_1" to="msw_js" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":msw_2" to="msw_xs" fromLane="0" toLane="1" via=":msw_6_0" dir="r" state="m"/>
    <connection from=":msw_6" to="msw_xs" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":msw_3" to="msw_jw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":msw_4" to="msw_js" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":msw_5" to="msw_xs" fromLane="0" toLane="1" via=":msw_7_0" dir="l" state="m"/>
    <connection from=":msw_7" to="msw_xs" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":re_0" to="re_rn" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":re_1" to="re_je" fromLane="0" toLane="1" via=":re_4_0" dir="r" state="m"/>
    <connection from=":re_4" to="re_je" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":re_1" to="re_je" fromLane="1" toLane="2" via=":re_4_1" dir="r" state="m"/>
    <connection from=":re_4" to="re_je" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":re_3" to="re_rn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rn_0" to="rn_rw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rn_1" to="rn_xn" fromLane="0" toLane="1" via=":rn_4_0" dir="r" state="m"/>
    <connection from=":rn_4" to="rn_xn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rn_1" to="rn_xn" fromLane="1" toLane="2" via=":rn_4_1" dir="r" state="m"/>
    <connection from=":rn_4" to="rn_xn" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rn_3" to="rn_rw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rs_0" to="rs_re" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rs_1" to="rs_xs" fromLane="0" toLane="1" via=":rs_4_0" dir="r" state="m"/>
    <connection from=":rs_4" to="rs_xs" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rs_1" to="rs_xs" fromLane="1" toLane="2" via=":rs_4_1" dir="r" state="m"/>
    <connection from=":rs_4" to="rs_xs" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rs_3" to="rs_re" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rw_0" to="rw_jw" fromLane="0" toLane="1" via=":rw_4_0" dir="r" state="m"/>
    <connection from=":rw_4" to="rw_jw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rw_0" to="rw_jw" fromLane="1" toLane="2" via=":rw_4_1" dir="r" state="m"/>
    <connection from=":rw_4" to="rw_jw" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rw_2" to="rw_rs" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rw_3" to="rw_rs" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":xn_0" to="xn_mnw" fromLane="0" toLane="1" via=":xn_14_0" dir="r" state="m"/>
    <connection from=":xn_14" to="xn_mnw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":xn_1" to="xn_rn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":xn_1" to="xn_rn" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":xn_3" to="xn_mne" fromLane="0" toLane="1" via=":xn_15_0" dir="l" state="m"/>
    <connection from=":xn_15" to="xn_mne" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":xn_4" to="xn_jn" fromLane="0" toLane="1" via=":xn_16_0" dir="r" state="m"/>
    <connection from=":xn_16" to="xn_jn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":xn_5" to="xn_mnw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":xn_6" to="xn_rn" fromLane="0" toLane="2" via=":xn_17_0" dir="l" state="m"/>
    <connection from=":xn_17" to="xn_rn" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":xn_7" to="xn_mne" fromLane="0" toLane="1" via=":xn_18_0" dir="r" state="m"/>
    <connection from=":xn_18" to="xn_mne" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":xn_8" to="xn_jn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":xn_8" to="xn_jn" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":xn_10" to="xn_mnw" fromLane="0" toLane="1" via=":xn_19_0" dir="l" state="m"/>
    <connection from=":xn_19" to="xn_mnw" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":xn_11" to="xn_rn" fromLane="0" toLane="1" via=":xn_20_0" dir="r" state="m"/>
    <connection from=":xn_20" to="xn_rn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":xn_12" to="xn_mne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":xn_13" to="xn_jn" fromLane="0" toLane="2" via=":xn_21_0" dir="l" state="m"/>
    <connection from=":xn_21" to="xn_jn" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":xs_0" to="xs_msw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":xs_1" to="xs_js" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":xs_1" to="xs_js" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":xs_3" to="xs_mse" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":xs_4" to="xs_rs" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":xs_5" to="xs_msw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":xs_6" to="xs_js" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":xs_7" to="xs_mse" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":xs_8" to="xs_rs" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":xs_8" to="xs_rs" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":xs_10" to="xs_msw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":xs_11" to="xs_js" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":xs_12" to="xs_mse" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":xs_13" to="xs_rs" fromLane="0" toLane="2" dir="l" state="M"/>

    <connection from=":je_c0" to=":je_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":je_c1" to=":je_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":je_c2" to=":je_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":je_w0" to=":je_c2" fromLane="0" toLane="0" tl="je" linkIndex="8" dir="s" state="M"/>
    <connection from=":je_w0" to="je_mne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mse_je" to=":je_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":je_w1" to=":je_c0" fromLane="0" toLane="0" tl="je" linkIndex="6" dir="s" state="M"/>
    <connection from=":je_w1" to="je_mse" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="re_je" to=":je_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":je_w2" to=":je_c1" fromLane="0" toLane="0" tl="je" linkIndex="7" dir="s" state="M"/>
    <connection from=":je_w2" to="je_re" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mne_je" to=":je_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jn_c0" to=":jn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jn_c1" to=":jn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jn_c2" to=":jn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jn_w0" to=":jn_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":jn_w0" to="jn_mnw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mne_jn" to=":jn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jn_w1" to=":jn_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":jn_w1" to="jn_mne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="xn_jn" to=":jn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jn_w2" to=":jn_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":jn_w2" to="jn_xn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mnw_jn" to=":jn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":js_c0" to=":js_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":js_c1" to=":js_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":js_c2" to=":js_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":js_w0" to=":js_c2" fromLane="0" toLane="0" tl="js" linkIndex="8" dir="s" state="M"/>
    <connection from=":js_w0" to="js_msw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="xs_js" to=":js_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":js_w1" to=":js_c0" fromLane="0" toLane="0" tl="js" linkIndex="6" dir="s" state="M"/>
    <connection from=":js_w1" to="js_xs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mse_js" to=":js_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":js_w2" to=":js_c1" fromLane="0" toLane="0" tl="js" linkIndex="7" dir="s" state="M"/>
    <connection from=":js_w2" to="js_mse" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="msw_js" to=":js_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jw_c0" to=":jw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jw_c1" to=":jw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jw_c2" to=":jw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jw_w0" to=":jw_c2" fromLane="0" toLane="0" tl="jw" linkIndex="8" dir="s" state="M"/>
    <connection from=":jw_w0" to="jw_msw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mnw_jw" to=":jw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jw_w1" to=":jw_c0" fromLane="0" toLane="0" tl="jw" linkIndex="6" dir="s" state="M"/>
    <connection from=":jw_w1" to="jw_mnw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rw_jw" to=":jw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":jw_w2" to=":jw_c1" fromLane="0" toLane="0" tl="jw" linkIndex="7" dir="s" state="M"/>
    <connection from=":jw_w2" to="jw_rw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="msw_jw" to=":jw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mne_c0" to=":mne_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mne_c1" to=":mne_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mne_c2" to=":mne_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mne_w0" to=":mne_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mne_w0" to="mne_jn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="je_mne" to=":mne_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mne_w1" to=":mne_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mne_w1" to="mne_je" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="xn_mne" to=":mne_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mne_w2" to=":mne_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mne_w2" to="mne_xn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="jn_mne" to=":mne_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mnw_c0" to=":mnw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mnw_c1" to=":mnw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mnw_c2" to=":mnw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mnw_w0" to=":mnw_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mnw_w0" to="mnw_jw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="jn_mnw" to=":mnw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mnw_w1" to=":mnw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mnw_w1" to="mnw_jn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="xn_mnw" to=":mnw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mnw_w2" to=":mnw_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mnw_w2" to="mnw_xn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="jw_mnw" to=":mnw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mse_c0" to=":mse_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mse_c1" to=":mse_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mse_c2" to=":mse_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mse_w0" to=":mse_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mse_w0" to="mse_xs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="je_mse" to=":mse_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mse_w1" to=":mse_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mse_w1" to="mse_je" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="js_mse" to=":mse_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mse_w2" to=":mse_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mse_w2" to="mse_js" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="xs_mse" to=":mse_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":msw_c0" to=":msw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":msw_c1" to=":msw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":msw_c2" to=":msw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":msw_w0" to=":msw_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":msw_w0" to="msw_jw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="xs_msw" to=":msw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":msw_w1" to=":msw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":msw_w1" to="msw_xs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="js_msw" to=":msw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":msw_w2" to=":msw_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":msw_w2" to="msw_js" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="jw_msw" to=":msw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":re_c0" to=":re_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":re_w0" to="re_rn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="je_re" to=":re_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":re_w1" to=":re_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":re_w1" to="re_je" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rs_re" to=":re_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rn_c0" to=":rn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rn_w0" to="rn_rw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="xn_rn" to=":rn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rn_w1" to=":rn_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rn_w1" to="rn_xn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="re_rn" to=":rn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rs_c0" to=":rs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rs_w0" to="rs_re" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="xs_rs" to=":rs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rs_w1" to=":rs_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rs_w1" to="rs_xs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rw_rs" to=":rs_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rw_c0" to=":rw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rw_w0" to=":rw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":rw_w0" to="rw_jw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rn_rw" to=":rw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rw_w1" to="rw_rs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="jw_rw" to=":rw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xn_c0" to=":xn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xn_c1" to=":xn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xn_c2" to=":xn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xn_c3" to=":xn_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xn_w0" to=":xn_c3" fromLane="0" toLane="0" tl="xn" linkIndex="17" dir="s" state="M"/>
    <connection from=":xn_w0" to="xn_mnw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="jn_xn" to=":xn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xn_w1" to=":xn_c0" fromLane="0" toLane="0" tl="xn" linkIndex="14" dir="s" state="M"/>
    <connection from=":xn_w1" to="xn_jn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mne_xn" to=":xn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xn_w2" to=":xn_c1" fromLane="0" toLane="0" tl="xn" linkIndex="15" dir="s" state="M"/>
    <connection from=":xn_w2" to="xn_mne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rn_xn" to=":xn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xn_w3" to=":xn_c2" fromLane="0" toLane="0" tl="xn" linkIndex="16" dir="s" state="M"/>
    <connection from=":xn_w3" to="xn_rn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mnw_xn" to=":xn_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xs_c0" to=":xs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xs_c1" to=":xs_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xs_c2" to=":xs_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xs_c3" to=":xs_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xs_w0" to=":xs_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":xs_w0" to="xs_msw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rs_xs" to=":xs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xs_w1" to=":xs_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":xs_w1" to="xs_rs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mse_xs" to=":xs_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xs_w2" to=":xs_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":xs_w2" to="xs_mse" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="js_xs" to=":xs_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":xs_w3" to=":xs_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":xs_w3" to="xs_js" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="msw_xs" to=":xs_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="re rn rs rw" edges="re_rn rn_rw rs_re rw_rs"/>

</net>
