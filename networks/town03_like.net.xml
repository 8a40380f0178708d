<?xml version="1.0" encoding="UTF-8"?>

<!-- town03_like.net.xml: built by harness.netbuild from networks/src/town03_like/ with netconvert 1.28.0, options: offset.disable-normalization sidewalks.guess default.sidewalk-width=2.0 crossings.guess no-turnarounds tls.default-type=static junctions.corner-detail=5 output.original-names=false xml-validation=never -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="50.00,50.00,450.00,450.00" origBoundary="50.00,50.00,450.00,450.00" projParameter="!"/>

    <edge id=":je_0" function="internal">
        <lane id=":je_0_0" index="0" disallow="pedestrian" speed="13.89" length="22.60" width="3.50" shape="451.28,238.70 451.28,261.30"/>
    </edge>
    <edge id=":je_1" function="internal">
        <lane id=":je_1_0" index="0" disallow="pedestrian" speed="8.89" length="6.88" width="3.50" shape="451.28,238.70 450.91,244.41 450.48,245.48"/>
    </edge>
    <edge id=":je_6" function="internal">
        <lane id=":je_6_0" index="0" disallow="pedestrian" speed="8.89" length="11.35" width="3.50" shape="450.48,245.48 449.26,248.49 446.33,250.93 442.12,251.75"/>
    </edge>
    <edge id=":je_2" function="internal">
        <lane id=":je_2_0" index="0" disallow="pedestrian" speed="6.57" length="5.14" width="3.50" shape="442.12,244.75 444.69,244.38 446.49,243.27 446.70,242.89"/>
    </edge>
    <edge id=":je_3" function="internal">
        <lane id=":je_3_0" index="0" disallow="pedestrian" speed="8.89" length="14.20" width="3.50" shape="442.12,248.25 446.33,249.07 449.26,251.51 450.91,255.59 451.02,257.28"/>
    </edge>
    <edge id=":je_7" function="internal">
        <lane id=":je_7_0" index="0" disallow="pedestrian" speed="6.57" length="4.28" width="3.50" shape="446.70,242.89 447.52,241.43 447.79,238.85"/>
    </edge>
    <edge id=":je_8" function="internal">
        <lane id=":je_8_0" index="0" disallow="pedestrian" speed="8.89" length="4.02" width="3.50" shape="451.02,257.28 451.28,261.30"/>
    </edge>
    <edge id=":je_4" function="internal">
        <lane id=":je_4_0" index="0" disallow="pedestrian" speed="6.57" length="5.14" width="3.50" shape="447.79,261.15 447.52,258.57 446.49,256.73 446.12,256.50"/>
    </edge>
    <edge id=":je_5" function="internal">
        <lane id=":je_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.31" width="3.50" shape="447.79,261.15 447.79,238.85"/>
    </edge>
    <edge id=":je_9" function="internal">
        <lane id=":je_9_0" index="0" disallow="pedestrian" speed="6.57" length="4.28" width="3.50" shape="446.12,256.50 444.69,255.62 442.12,255.25"/>
    </edge>
    <edge id=":je_c0" function="crossing" crossingEdges="je_mse mse_je">
        <lane id=":je_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="446.12,240.92 453.11,240.63" outlineShape="446.04,238.92 453.03,238.63 455.03,242.55 455.03,238.55 453.13,238.62 453.20,242.62 446.20,242.92 444.08,242.64 444.37,242.55 445.14,241.98 445.68,241.19 445.98,240.17"/>
    </edge>
    <edge id=":je_c1" function="crossing" crossingEdges="je_re re_je">
        <lane id=":je_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="444.12,257.00 444.12,243.00" outlineShape="442.12,257.00 442.12,242.90 443.37,242.89 444.37,242.55 445.14,241.98 445.68,241.19 445.76,240.90 446.12,243.00 446.12,257.00 445.76,259.10 445.68,258.81 445.14,258.02 444.37,257.45 443.37,257.11"/>
    </edge>
    <edge id=":je_c2" function="crossing" crossingEdges="je_mne mne_je">
        <lane id=":je_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="453.11,259.37 446.12,259.08" outlineShape="453.03,261.37 446.04,261.08 445.98,259.83 445.68,258.81 445.14,258.02 444.37,257.45 444.08,257.36 446.20,257.08 453.20,257.38"/>
    </edge>
    <edge id=":je_w0" function="walkingarea">
        <lane id=":je_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.61" width="4.00" shape="453.20,257.38 453.03,261.37 455.03,261.45 455.03,238.55 453.03,238.63 453.20,242.62"/>
    </edge>
    <edge id=":je_w1" function="walkingarea">
        <lane id=":je_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="446.04,238.92 444.04,239.00 442.12,241.00 442.12,243.00 443.37,242.89 444.37,242.55 445.14,241.98 445.68,241.19 445.98,240.17"/>
    </edge>
    <edge id=":je_w2" function="walkingarea">
        <lane id=":je_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="442.12,257.00 442.12,259.00 444.04,261.00 446.04,261.08 445.98,259.83 445.68,258.81 445.14,258.02 444.37,257.45 443.37,257.11"/>
    </edge>
    <edge id=":jn_0" function="internal">
        <lane id=":jn_0_0" index="0" disallow="pedestrian" speed="13.89" length="22.60" width="3.50" shape="261.30,451.28 238.70,451.28"/>
    </edge>
    <edge id=":jn_1" function="internal">
        <lane id=":jn_1_0" index="0" disallow="pedestrian" speed="8.89" length="6.88" width="3.50" shape="261.30,451.28 255.59,450.91 254.52,450.48"/>
    </edge>
    <edge id=":jn_6" function="internal">
        <lane id=":jn_6_0" index="0" disallow="pedestrian" speed="8.89" length="11.35" width="3.50" shape="254.52,450.48 251.51,449.26 249.07,446.33 248.25,442.12"/>
    </edge>
    <edge id=":jn_2" function="internal">
        <lane id=":jn_2_0" index="0" disallow="pedestrian" speed="6.57" length="9.42" width="3.50" shape="255.25,442.12 255.62,444.69 256.73,446.49 258.57,447.53 261.15,447.79"/>
    </edge>
    <edge id=":jn_3" function="internal">
        <lane id=":jn_3_0" index="0" disallow="pedestrian" speed="8.89" length="18.22" width="3.50" shape="251.75,442.12 250.93,446.33 248.49,449.26 244.41,450.91 238.70,451.28"/>
    </edge>
    <edge id=":jn_4" function="internal">
        <lane id=":jn_4_0" index="0" disallow="pedestrian" speed="6.57" length="5.14" width="3.50" shape="238.85,447.79 241.43,447.53 243.27,446.49 243.50,446.12"/>
    </edge>
    <edge id=":jn_5" function="internal">
        <lane id=":jn_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.31" width="3.50" shape="238.85,447.79 261.15,447.79"/>
    </edge>
    <edge id=":jn_7" function="internal">
        <lane id=":jn_7_0" index="0" disallow="pedestrian" speed="6.57" length="4.28" width="3.50" shape="243.50,446.12 244.38,444.69 244.75,442.12"/>
    </edge>
    <edge id=":jn_c0" function="crossing" crossingEdges="jn_mne mne_jn">
        <lane id=":jn_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="259.08,446.12 259.37,453.12" outlineShape="261.08,445.94 261.37,453.13 257.45,455.03 261.45,455.03 261.37,453.03 257.37,453.20 257.08,446.20 257.36,444.09 257.45,444.37 258.02,445.14 258.81,445.68 259.83,445.98"/>
    </edge>
    <edge id=":jn_c1" function="crossing" crossingEdges="jn_xn xn_jn">
        <lane id=":jn_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="243.00,444.12 257.00,444.12" outlineShape="242.90,442.12 257.00,442.12 257.11,443.37 257.45,444.37 258.02,445.14 258.81,445.68 259.11,445.76 257.00,446.12 243.00,446.12 240.89,445.76 241.19,445.68 241.98,445.14 242.55,444.37 242.89,443.37"/>
    </edge>
    <edge id=":jn_c2" function="crossing" crossingEdges="jn_mnw mnw_jn">
        <lane id=":jn_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="240.63,453.12 240.92,446.12" outlineShape="238.63,453.03 238.92,446.04 240.17,445.98 241.19,445.68 241.98,445.14 242.55,444.37 242.64,444.09 242.92,446.20 242.63,453.20"/>
    </edge>
    <edge id=":jn_w0" function="walkingarea">
        <lane id=":jn_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.61" width="4.00" shape="242.63,453.20 238.63,453.03 238.55,455.03 261.45,455.03 261.37,453.03 257.37,453.20"/>
    </edge>
    <edge id=":jn_w1" function="walkingarea">
        <lane id=":jn_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="261.08,446.04 261.00,444.04 259.00,442.12 257.00,442.12 257.11,443.37 257.45,444.37 258.02,445.14 258.81,445.68 259.83,445.98"/>
    </edge>
    <edge id=":jn_w2" function="walkingarea">
        <lane id=":jn_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="243.00,442.12 241.00,442.12 239.00,444.04 238.92,446.04 240.17,445.98 241.19,445.68 241.98,445.14 242.55,444.37 242.89,443.37"/>
    </edge>
    <edge id=":js_0" function="internal">
        <lane id=":js_0_0" index="0" disallow="pedestrian" speed="6.57" length="5.14" width="3.50" shape="244.75,57.88 244.38,55.31 243.27,53.51 242.90,53.29"/>
    </edge>
    <edge id=":js_1" function="internal">
        <lane id=":js_1_0" index="0" disallow="pedestrian" speed="8.89" length="14.20" width="3.50" shape="248.25,57.88 249.07,53.67 251.51,50.74 255.59,49.09 257.28,48.98"/>
    </edge>
    <edge id=":js_6" function="internal">
        <lane id=":js_6_0" index="0" disallow="pedestrian" speed="6.57" length="4.28" width="3.50" shape="242.90,53.29 241.43,52.47 238.85,52.21"/>
    </edge>
    <edge id=":js_7" function="internal">
        <lane id=":js_7_0" index="0" disallow="pedestrian" speed="8.89" length="4.02" width="3.50" shape="257.28,48.98 261.30,48.72"/>
    </edge>
    <edge id=":js_2" function="internal">
        <lane id=":js_2_0" index="0" disallow="pedestrian" speed="6.57" length="5.14" width="3.50" shape="261.15,52.21 258.57,52.47 256.73,53.51 256.50,53.88"/>
    </edge>
    <edge id=":js_3" function="internal">
        <lane id=":js_3_0" index="0" disallow="pedestrian" speed="13.89" length="22.31" width="3.50" shape="261.15,52.21 238.85,52.21"/>
    </edge>
    <edge id=":js_8" function="internal">
        <lane id=":js_8_0" index="0" disallow="pedestrian" speed="6.57" length="4.28" width="3.50" shape="256.50,53.88 255.62,55.31 255.25,57.88"/>
    </edge>
    <edge id=":js_4" function="internal">
        <lane id=":js_4_0" index="0" disallow="pedestrian" speed="13.89" length="22.60" width="3.50" shape="238.70,48.72 261.30,48.72"/>
    </edge>
    <edge id=":js_5" function="internal">
        <lane id=":js_5_0" index="0" disallow="pedestrian" speed="8.89" length="6.88" width="3.50" shape="238.70,48.72 244.41,49.09 245.48,49.52"/>
    </edge>
    <edge id=":js_9" function="internal">
        <lane id=":js_9_0" index="0" disallow="pedestrian" speed="8.89" length="11.35" width="3.50" shape="245.48,49.52 248.49,50.74 250.93,53.67 251.75,57.88"/>
    </edge>
    <edge id=":js_c0" function="crossing" crossingEdges="js_xs xs_js">
        <lane id=":js_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="257.00,55.88 243.00,55.88" outlineShape="257.00,57.88 242.90,57.88 242.89,56.63 242.55,55.63 241.98,54.86 241.19,54.32 240.89,54.24 243.00,53.88 257.00,53.88 259.11,54.24 258.81,54.32 258.02,54.86 257.45,55.63 257.11,56.63"/>
    </edge>
    <edge id=":js_c1" function="crossing" crossingEdges="js_mse mse_js">
        <lane id=":js_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="259.37,46.88 259.08,53.88" outlineShape="261.37,46.97 261.08,53.96 259.83,54.02 258.81,54.32 258.02,54.86 257.45,55.63 257.36,55.91 257.08,53.80 257.37,46.80 261.37,46.87 261.45,44.97 257.45,44.97"/>
    </edge>
    <edge id=":js_c2" function="crossing" crossingEdges="js_msw msw_js">
        <lane id=":js_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="240.92,53.88 240.63,46.88" outlineShape="238.92,53.96 238.63,46.97 242.55,44.97 238.55,44.97 238.63,46.87 242.63,46.80 242.92,53.80 242.64,55.91 242.55,55.63 241.98,54.86 241.19,54.32 240.17,54.02"/>
    </edge>
    <edge id=":js_w0" function="walkingarea">
        <lane id=":js_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="238.92,53.96 239.00,55.96 241.00,57.88 243.00,57.88 242.89,56.63 242.55,55.63 241.98,54.86 241.19,54.32 240.17,54.02"/>
    </edge>
    <edge id=":js_w1" function="walkingarea">
        <lane id=":js_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="257.00,57.88 259.00,57.88 261.00,55.96 261.08,53.96 259.83,54.02 258.81,54.32 258.02,54.86 257.45,55.63 257.11,56.63"/>
    </edge>
    <edge id=":js_w2" function="walkingarea">
        <lane id=":js_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.61" width="4.00" shape="257.37,46.80 261.37,46.97 261.45,44.97 238.55,44.97 238.63,46.97 242.63,46.80"/>
    </edge>
    <edge id=":jw_0" function="internal">
        <lane id=":jw_0_0" index="0" disallow="pedestrian" speed="13.89" length="22.60" width="3.50" shape="48.72,261.30 48.72,238.70"/>
    </edge>
    <edge id=":jw_1" function="internal">
        <lane id=":jw_1_0" index="0" disallow="pedestrian" speed="8.89" length="6.88" width="3.50" shape="48.72,261.30 49.09,255.59 49.52,254.52"/>
    </edge>
    <edge id=":jw_6" function="internal">
        <lane id=":jw_6_0" index="0" disallow="pedestrian" speed="8.89" length="11.35" width="3.50" shape="49.52,254.52 50.74,251.51 53.67,249.07 57.88,248.25"/>
    </edge>
    <edge id=":jw_2" function="internal">
        <lane id=":jw_2_0" index="0" disallow="pedestrian" speed="6.57" length="5.14" width="3.50" shape="57.88,255.25 55.31,255.62 53.51,256.73 53.30,257.11"/>
    </edge>
    <edge id=":jw_3" function="internal">
        <lane id=":jw_3_0" index="0" disallow="pedestrian" speed="8.89" length="14.20" width="3.50" shape="57.88,251.75 53.67,250.93 50.74,248.49 49.09,244.41 48.98,242.72"/>
    </edge>
    <edge id=":jw_7" function="internal">
        <lane id=":jw_7_0" index="0" disallow="pedestrian" speed="6.57" length="4.28" width="3.50" shape="53.30,257.11 52.48,258.57 52.21,261.15"/>
    </edge>
    <edge id=":jw_8" function="internal">
        <lane id=":jw_8_0" index="0" disallow="pedestrian" speed="8.89" length="4.02" width="3.50" shape="48.98,242.72 48.72,238.70"/>
    </edge>
    <edge id=":jw_4" function="internal">
        <lane id=":jw_4_0" index="0" disallow="pedestrian" speed="6.57" length="5.14" width="3.50" shape="52.21,238.85 52.48,241.43 53.51,243.27 53.88,243.50"/>
    </edge>
    <edge id=":jw_5" function="internal">
        <lane id=":jw_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.31" width="3.50" shape="52.21,238.85 52.21,261.15"/>
    </edge>
    <edge id=":jw_9" function="internal">
        <lane id=":jw_9_0" index="0" disallow="pedestrian" speed="6.57" length="4.28" width="3.50" shape="53.88,243.50 55.31,244.38 57.88,244.75"/>
    </edge>
    <edge id=":jw_c0" function="crossing" crossingEdges="jw_mnw mnw_jw">
        <lane id=":jw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="53.88,259.08 46.89,259.37" outlineShape="53.96,261.08 46.97,261.37 44.97,257.45 44.97,261.45 46.97,261.37 46.80,257.38 53.80,257.08 55.92,257.36 55.63,257.45 54.86,258.02 54.32,258.81 54.02,259.83"/>
    </edge>
    <edge id=":jw_c1" function="crossing" crossingEdges="jw_rw rw_jw">
        <lane id=":jw_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="55.88,243.00 55.88,257.00" outlineShape="57.88,242.90 57.88,257.00 56.63,257.11 55.63,257.45 54.86,258.02 54.32,258.81 54.24,259.10 53.88,257.00 53.88,243.00 54.24,240.90 54.32,241.19 54.86,241.98 55.63,242.55 56.63,242.89"/>
    </edge>
    <edge id=":jw_c2" function="crossing" crossingEdges="jw_msw msw_jw">
        <lane id=":jw_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="46.89,240.63 53.88,240.92" outlineShape="46.97,238.63 53.96,238.92 54.06,238.92 54.02,240.17 54.32,241.19 54.86,241.98 55.63,242.55 55.92,242.64 53.80,242.92 46.80,242.62 46.97,238.63 46.87,238.62"/>
    </edge>
    <edge id=":jw_w0" function="walkingarea">
        <lane id=":jw_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.61" width="4.00" shape="46.80,242.62 46.97,238.63 44.97,238.55 44.97,261.45 46.97,261.37 46.80,257.38"/>
    </edge>
    <edge id=":jw_w1" function="walkingarea">
        <lane id=":jw_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="53.96,261.08 55.96,261.00 57.88,259.00 57.88,257.00 56.63,257.11 55.63,257.45 54.86,258.02 54.32,258.81 54.02,259.83"/>
    </edge>
    <edge id=":jw_w2" function="walkingarea">
        <lane id=":jw_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="57.88,243.00 57.88,241.00 55.96,239.00 53.96,238.92 54.02,240.17 54.32,241.19 54.86,241.98 55.63,242.55 56.63,242.89"/>
    </edge>
    <edge id=":mne_0" function="internal">
        <lane id=":mne_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.97" width="3.50" shape="421.16,356.52 411.02,371.36"/>
    </edge>
    <edge id=":mne_1" function="internal">
        <lane id=":mne_1_0" index="0" disallow="pedestrian" speed="11.65" length="3.68" width="3.50" shape="421.16,356.52 418.93,358.81 418.49,359.01"/>
    </edge>
    <edge id=":mne_6" function="internal">
        <lane id=":mne_6_0" index="0" disallow="pedestrian" speed="11.65" length="14.61" width="3.50" shape="418.49,359.01 415.38,360.44 410.50,361.42 404.30,361.75"/>
    </edge>
    <edge id=":mne_2" function="internal">
        <lane id=":mne_2_0" index="0" disallow="pedestrian" speed="10.50" length="14.73" width="3.50" shape="404.30,358.25 409.57,358.03 413.64,357.37 416.50,356.26 418.16,354.72"/>
    </edge>
    <edge id=":mne_3" function="internal">
        <lane id=":mne_3_0" index="0" disallow="pedestrian" speed="8.08" length="21.24" width="3.50" shape="404.30,358.25 410.78,359.07 414.05,361.53 414.14,365.62 411.02,371.36"/>
    </edge>
    <edge id=":mne_4" function="internal">
        <lane id=":mne_4_0" index="0" disallow="pedestrian" speed="6.30" length="8.16" width="3.50" shape="408.18,369.31 409.98,366.00 409.93,363.64 408.30,362.42"/>
    </edge>
    <edge id=":mne_5" function="internal">
        <lane id=":mne_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.68" width="3.50" shape="408.18,369.31 418.16,354.72"/>
    </edge>
    <edge id=":mne_7" function="internal">
        <lane id=":mne_7_0" index="0" disallow="pedestrian" speed="6.30" length="4.10" width="3.50" shape="408.30,362.42 408.04,362.22 404.30,361.75"/>
    </edge>
    <edge id=":mne_c0" function="crossing" crossingEdges="mne_je je_mne">
        <lane id=":mne_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="415.63,355.53 421.63,359.14" outlineShape="416.66,353.82 422.66,357.42 422.75,357.47 422.66,357.42 420.60,360.85 412.36,355.89 412.77,355.83 414.57,355.31 415.87,354.64"/>
    </edge>
    <edge id=":mne_c1" function="crossing" crossingEdges="mne_xn xn_mne">
        <lane id=":mne_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="406.30,363.50 406.30,356.50" outlineShape="404.30,363.50 404.30,356.50 407.63,356.43 408.30,356.37 408.30,356.50 408.30,363.50 408.00,365.55 407.87,364.70 407.20,364.03 406.01,363.63"/>
    </edge>
    <edge id=":mne_c2" function="crossing" crossingEdges="mne_jn jn_mne">
        <lane id=":mne_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="413.61,370.75 407.93,366.67" outlineShape="412.44,372.38 406.76,368.29 407.65,366.83 408.02,365.63 407.87,364.70 407.26,364.09 409.09,365.04 414.78,369.13"/>
    </edge>
    <edge id=":mne_w0" function="walkingarea">
        <lane id=":mne_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.52" width="4.00" shape="414.78,369.13 412.44,372.38 414.07,373.54 424.38,358.45 422.66,357.42 420.60,360.85"/>
    </edge>
    <edge id=":mne_w1" function="walkingarea">
        <lane id=":mne_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.82" width="4.00" shape="416.66,353.82 414.95,352.79 404.30,354.50 404.30,356.50 407.63,356.43 410.45,356.20 412.77,355.83 414.57,355.31 415.87,354.64"/>
    </edge>
    <edge id=":mne_w2" function="walkingarea">
        <lane id=":mne_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="404.30,363.50 404.30,365.50 405.14,367.12 406.76,368.29 407.65,366.83 408.02,365.63 407.87,364.70 407.20,364.03 406.01,363.63"/>
    </edge>
    <edge id=":mnw_0" function="internal">
        <lane id=":mnw_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.97" width="3.50" shape="88.98,371.36 78.84,356.52"/>
    </edge>
    <edge id=":mnw_1" function="internal">
        <lane id=":mnw_1_0" index="0" disallow="pedestrian" speed="8.08" length="6.65" width="3.50" shape="88.98,371.36 85.86,365.62 85.87,365.50"/>
    </edge>
    <edge id=":mnw_6" function="internal">
        <lane id=":mnw_6_0" index="0" disallow="pedestrian" speed="8.08" length="14.59" width="3.50" shape="85.87,365.50 85.95,361.53 89.22,359.07 95.70,358.25"/>
    </edge>
    <edge id=":mnw_2" function="internal">
        <lane id=":mnw_2_0" index="0" disallow="pedestrian" speed="6.30" length="12.26" width="3.50" shape="95.70,361.75 91.96,362.22 90.07,363.64 90.02,366.00 91.82,369.31"/>
    </edge>
    <edge id=":mnw_3" function="internal">
        <lane id=":mnw_3_0" index="0" disallow="pedestrian" speed="11.65" length="18.29" width="3.50" shape="95.70,361.75 89.50,361.42 84.62,360.44 81.07,358.81 78.84,356.52"/>
    </edge>
    <edge id=":mnw_4" function="internal">
        <lane id=":mnw_4_0" index="0" disallow="pedestrian" speed="10.50" length="10.73" width="3.50" shape="81.84,354.72 83.50,356.26 86.36,357.37 90.43,358.03 91.70,358.08"/>
    </edge>
    <edge id=":mnw_5" function="internal">
        <lane id=":mnw_5_0" index="0" disallow="pedestrian" speed="13.89" length="17.68" width="3.50" shape="81.84,354.72 91.82,369.31"/>
    </edge>
    <edge id=":mnw_7" function="internal">
        <lane id=":mnw_7_0" index="0" disallow="pedestrian" speed="10.50" length="4.00" width="3.50" shape="91.70,358.08 95.70,358.25"/>
    </edge>
    <edge id=":mnw_c0" function="crossing" crossingEdges="mnw_jn jn_mnw">
        <lane id=":mnw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="92.07,366.67 86.39,370.75" outlineShape="93.24,368.29 87.56,372.38 83.68,370.24 85.93,373.54 87.47,372.44 85.22,369.13 90.91,365.04 92.74,364.09 92.13,364.70 91.98,365.63 92.35,366.83"/>
    </edge>
    <edge id=":mnw_c1" function="crossing" crossingEdges="mnw_xn xn_mnw">
        <lane id=":mnw_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="93.70,356.50 93.70,363.50" outlineShape="95.70,356.50 95.70,363.50 93.99,363.63 92.80,364.03 92.13,364.70 92.00,365.55 91.70,363.50 91.70,356.50 91.70,356.37 92.37,356.43"/>
    </edge>
    <edge id=":mnw_c2" function="crossing" crossingEdges="mnw_jw jw_mnw">
        <lane id=":mnw_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="78.37,359.14 84.37,355.53" outlineShape="77.25,357.47 83.42,353.76 83.51,353.71 83.34,353.82 84.13,354.64 85.43,355.31 87.23,355.83 87.64,355.89 79.40,360.85 77.34,357.42 75.62,358.45 85.93,373.54 87.56,372.38 85.22,369.13 79.40,360.85"/>
    </edge>
    <edge id=":mnw_w0" function="walkingarea">
        <lane id=":mnw_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.52" width="4.00" shape="79.40,360.85 77.34,357.42 75.62,358.45 85.93,373.54 87.56,372.38 85.22,369.13"/>
    </edge>
    <edge id=":mnw_w1" function="walkingarea">
        <lane id=":mnw_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="93.24,368.29 94.86,367.12 95.70,365.50 95.70,363.50 93.99,363.63 92.80,364.03 92.13,364.70 91.98,365.63 92.35,366.83"/>
    </edge>
    <edge id=":mnw_w2" function="walkingarea">
        <lane id=":mnw_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.82" width="4.00" shape="95.70,356.50 95.70,354.50 85.05,352.79 83.34,353.82 84.13,354.64 85.43,355.31 87.23,355.83 89.55,356.20 92.37,356.43"/>
    </edge>
    <edge id=":mse_0" function="internal">
        <lane id=":mse_0_0" index="0" disallow="pedestrian" speed="10.50" length="10.73" width="3.50" shape="418.16,145.28 416.50,143.74 413.64,142.63 409.57,141.97 408.30,141.92"/>
    </edge>
    <edge id=":mse_1" function="internal">
        <lane id=":mse_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.68" width="3.50" shape="418.16,145.28 408.18,130.69"/>
    </edge>
    <edge id=":mse_6" function="internal">
        <lane id=":mse_6_0" index="0" disallow="pedestrian" speed="10.50" length="4.00" width="3.50" shape="408.30,141.92 404.30,141.75"/>
    </edge>
    <edge id=":mse_2" function="internal">
        <lane id=":mse_2_0" index="0" disallow="pedestrian" speed="13.89" length="17.97" width="3.50" shape="411.02,128.64 421.16,143.48"/>
    </edge>
    <edge id=":mse_3" function="internal">
        <lane id=":mse_3_0" index="0" disallow="pedestrian" speed="8.08" length="6.65" width="3.50" shape="411.02,128.64 414.14,134.38 414.13,134.50"/>
    </edge>
    <edge id=":mse_7" function="internal">
        <lane id=":mse_7_0" index="0" disallow="pedestrian" speed="8.08" length="14.59" width="3.50" shape="414.13,134.50 414.05,138.47 410.78,140.93 404.30,141.75"/>
    </edge>
    <edge id=":mse_4" function="internal">
        <lane id=":mse_4_0" index="0" disallow="pedestrian" speed="6.30" length="12.26" width="3.50" shape="404.30,138.25 408.04,137.78 409.93,136.36 409.98,134.00 408.18,130.69"/>
    </edge>
    <edge id=":mse_5" function="internal">
        <lane id=":mse_5_0" index="0" disallow="pedestrian" speed="11.65" length="18.29" width="3.50" shape="404.30,138.25 410.50,138.58 415.38,139.56 418.93,141.19 421.16,143.48"/>
    </edge>
    <edge id=":mse_c0" function="crossing" crossingEdges="mse_je je_mse">
        <lane id=":mse_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="421.63,140.86 415.63,144.47" outlineShape="422.66,142.58 416.66,146.18 415.87,145.36 414.57,144.69 412.77,144.17 412.36,144.11 420.60,139.15 422.75,142.53 424.38,141.55 414.07,126.46 412.44,127.62 414.78,130.87 420.60,139.15"/>
    </edge>
    <edge id=":mse_c1" function="crossing" crossingEdges="mse_js js_mse">
        <lane id=":mse_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="407.93,133.33 413.61,129.25" outlineShape="406.68,131.77 412.44,127.62 416.32,129.76 414.07,126.46 412.44,127.62 414.78,130.87 409.09,134.96 407.26,135.91 407.87,135.30 408.02,134.37 407.65,133.17"/>
    </edge>
    <edge id=":mse_c2" function="crossing" crossingEdges="mse_xs xs_mse">
        <lane id=":mse_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="406.30,143.50 406.30,136.50" outlineShape="404.30,143.60 404.30,136.40 406.01,136.37 407.20,135.97 407.87,135.30 408.00,134.45 408.30,136.50 408.30,143.50 408.30,143.63 407.63,143.57"/>
    </edge>
    <edge id=":mse_w0" function="walkingarea">
        <lane id=":mse_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.82" width="4.00" shape="404.30,143.50 404.30,145.50 414.95,147.21 416.66,146.18 415.87,145.36 414.57,144.69 412.77,144.17 410.45,143.80 407.63,143.57"/>
    </edge>
    <edge id=":mse_w1" function="walkingarea">
        <lane id=":mse_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.52" width="4.00" shape="420.60,139.15 422.66,142.58 424.38,141.55 414.07,126.46 412.44,127.62 414.78,130.87"/>
    </edge>
    <edge id=":mse_w2" function="walkingarea">
        <lane id=":mse_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="406.76,131.71 405.14,132.88 404.30,134.50 404.30,136.50 406.01,136.37 407.20,135.97 407.87,135.30 408.02,134.37 407.65,133.17"/>
    </edge>
    <edge id=":msw_0" function="internal">
        <lane id=":msw_0_0" index="0" disallow="pedestrian" speed="10.50" length="14.73" width="3.50" shape="95.70,141.75 90.43,141.97 86.36,142.63 83.50,143.74 81.84,145.28"/>
    </edge>
    <edge id=":msw_1" function="internal">
        <lane id=":msw_1_0" index="0" disallow="pedestrian" speed="8.08" length="21.24" width="3.50" shape="95.70,141.75 89.22,140.93 85.95,138.47 85.86,134.38 88.98,128.64"/>
    </edge>
    <edge id=":msw_2" function="internal">
        <lane id=":msw_2_0" index="0" disallow="pedestrian" speed="6.30" length="8.16" width="3.50" shape="91.82,130.69 90.02,134.00 90.07,136.36 91.70,137.58"/>
    </edge>
    <edge id=":msw_3" function="internal">
        <lane id=":msw_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.68" width="3.50" shape="91.82,130.69 81.84,145.28"/>
    </edge>
    <edge id=":msw_6" function="internal">
        <lane id=":msw_6_0" index="0" disallow="pedestrian" speed="6.30" length="4.10" width="3.50" shape="91.70,137.58 91.96,137.78 95.70,138.25"/>
    </edge>
    <edge id=":msw_4" function="internal">
        <lane id=":msw_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.97" width="3.50" shape="78.84,143.48 88.98,128.64"/>
    </edge>
    <edge id=":msw_5" function="internal">
        <lane id=":msw_5_0" index="0" disallow="pedestrian" speed="11.65" length="3.68" width="3.50" shape="78.84,143.48 81.07,141.19 81.51,140.99"/>
    </edge>
    <edge id=":msw_7" function="internal">
        <lane id=":msw_7_0" index="0" disallow="pedestrian" speed="11.65" length="14.61" width="3.50" shape="81.51,140.99 84.62,139.56 89.50,138.58 95.70,138.25"/>
    </edge>
    <edge id=":msw_c0" function="crossing" crossingEdges="msw_xs xs_msw">
        <lane id=":msw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="93.70,136.50 93.70,143.50" outlineShape="95.70,136.40 95.70,143.60 92.37,143.57 91.70,143.63 91.70,143.50 91.70,136.50 92.00,134.45 92.13,135.30 92.80,135.97 93.99,136.37"/>
    </edge>
    <edge id=":msw_c1" function="crossing" crossingEdges="msw_js js_msw">
        <lane id=":msw_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="86.39,129.25 92.07,133.33" outlineShape="87.56,127.62 93.24,131.71 92.35,133.17 91.98,134.37 92.13,135.30 92.74,135.91 90.91,134.96 85.22,130.87 87.47,127.56 85.93,126.46 83.68,129.76"/>
    </edge>
    <edge id=":msw_c2" function="crossing" crossingEdges="msw_jw jw_msw">
        <lane id=":msw_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="84.37,144.47 78.37,140.86" outlineShape="83.34,146.18 77.34,142.58 79.40,139.15 87.64,144.11 87.23,144.17 85.43,144.69 84.13,145.36"/>
    </edge>
    <edge id=":msw_w0" function="walkingarea">
        <lane id=":msw_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.82" width="4.00" shape="83.34,146.18 85.05,147.21 95.70,145.50 95.70,143.50 92.37,143.57 89.55,143.80 87.23,144.17 85.43,144.69 84.13,145.36"/>
    </edge>
    <edge id=":msw_w1" function="walkingarea">
        <lane id=":msw_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="95.70,136.50 95.70,134.50 94.86,132.88 93.24,131.71 92.35,133.17 91.98,134.37 92.13,135.30 92.80,135.97 93.99,136.37"/>
    </edge>
    <edge id=":msw_w2" function="walkingarea">
        <lane id=":msw_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.52" width="4.00" shape="85.22,130.87 87.56,127.62 85.93,126.46 75.62,141.55 77.34,142.58 79.40,139.15"/>
    </edge>
    <edge id=":re_0" function="internal">
        <lane id=":re_0_0" index="0" disallow="pedestrian" speed="7.76" length="8.80" width="4.50" shape="278.67,255.25 276.58,255.55 274.76,256.47 273.21,257.99 271.94,260.12"/>
    </edge>
    <edge id=":re_1" function="internal">
        <lane id=":re_1_0" index="0" disallow="pedestrian" speed="7.85" length="4.53" width="3.50" shape="271.94,239.88 273.21,242.01 274.67,243.45"/>
        <lane id=":re_1_1" index="1" disallow="pedestrian" speed="8.72" length="5.64" width="3.50" shape="271.94,239.88 273.82,243.54 274.67,244.81"/>
    </edge>
    <edge id=":re_3" function="internal">
        <lane id=":re_3_0" index="0" disallow="pedestrian" speed="8.33" length="20.90" width="4.50" shape="271.94,239.88 273.71,244.94 274.30,250.00 273.71,255.06 271.94,260.12"/>
    </edge>
    <edge id=":re_4" function="internal">
        <lane id=":re_4_0" index="0" disallow="pedestrian" speed="7.85" length="4.27" width="3.50" shape="274.67,243.45 274.76,243.53 276.58,244.45 278.67,244.75"/>
        <lane id=":re_4_1" index="1" disallow="pedestrian" speed="8.72" length="5.44" width="3.50" shape="274.67,244.81 275.57,246.16 277.19,247.73 278.67,248.25"/>
    </edge>
    <edge id=":re_c0" function="crossing" crossingEdges="re_je je_re">
        <lane id=":re_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="276.67,243.00 276.67,257.00" outlineShape="278.67,242.90 278.67,257.00 277.77,257.11 276.91,257.45 276.10,258.02 275.35,258.81 274.67,259.78 274.67,240.22 275.35,241.19 276.10,241.98 276.91,242.55 277.77,242.89"/>
    </edge>
    <edge id=":re_w0" function="walkingarea">
        <lane id=":re_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="274.46,260.03 276.28,260.88 278.67,259.00 278.67,257.00 277.77,257.11 276.91,257.45 276.10,258.02 275.35,258.81 274.64,259.82"/>
    </edge>
    <edge id=":re_w1" function="walkingarea">
        <lane id=":re_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="278.67,243.00 278.67,241.00 276.28,239.12 274.46,239.97 274.64,240.18 275.35,241.19 276.10,241.98 276.91,242.55 277.77,242.89"/>
    </edge>
    <edge id=":rn_0" function="internal">
        <lane id=":rn_0_0" index="0" disallow="pedestrian" speed="7.76" length="8.80" width="4.50" shape="244.75,278.67 244.45,276.58 243.53,274.76 242.01,273.21 239.88,271.94"/>
    </edge>
    <edge id=":rn_1" function="internal">
        <lane id=":rn_1_0" index="0" disallow="pedestrian" speed="7.85" length="4.53" width="3.50" shape="260.12,271.94 257.99,273.21 256.55,274.67"/>
        <lane id=":rn_1_1" index="1" disallow="pedestrian" speed="8.72" length="5.64" width="3.50" shape="260.12,271.94 256.46,273.82 255.19,274.67"/>
    </edge>
    <edge id=":rn_3" function="internal">
        <lane id=":rn_3_0" index="0" disallow="pedestrian" speed="8.33" length="20.90" width="4.50" shape="260.12,271.94 255.06,273.71 250.00,274.30 244.94,273.71 239.88,271.94"/>
    </edge>
    <edge id=":rn_4" function="internal">
        <lane id=":rn_4_0" index="0" disallow="pedestrian" speed="7.85" length="4.27" width="3.50" shape="256.55,274.67 256.47,274.76 255.55,276.58 255.25,278.67"/>
        <lane id=":rn_4_1" index="1" disallow="pedestrian" speed="8.72" length="5.44" width="3.50" shape="255.19,274.67 253.84,275.57 252.27,277.19 251.75,278.67"/>
    </edge>
    <edge id=":rn_c0" function="crossing" crossingEdges="rn_xn xn_rn">
        <lane id=":rn_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="257.00,276.67 243.00,276.67" outlineShape="257.00,278.67 242.90,278.67 242.89,277.77 242.55,276.91 241.98,276.10 241.19,275.35 240.22,274.67 259.78,274.67 258.81,275.35 258.02,276.10 257.45,276.91 257.11,277.77"/>
    </edge>
    <edge id=":rn_w0" function="walkingarea">
        <lane id=":rn_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="239.97,274.46 239.12,276.28 241.00,278.67 243.00,278.67 242.89,277.77 242.55,276.91 241.98,276.10 241.19,275.35 240.18,274.64"/>
    </edge>
    <edge id=":rn_w1" function="walkingarea">
        <lane id=":rn_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="257.00,278.67 259.00,278.67 260.88,276.28 260.03,274.46 259.82,274.64 258.81,275.35 258.02,276.10 257.45,276.91 257.11,277.77"/>
    </edge>
    <edge id=":rs_0" function="internal">
        <lane id=":rs_0_0" index="0" disallow="pedestrian" speed="7.76" length="8.80" width="4.50" shape="255.25,221.33 255.55,223.42 256.47,225.24 257.99,226.79 260.12,228.06"/>
    </edge>
    <edge id=":rs_1" function="internal">
        <lane id=":rs_1_0" index="0" disallow="pedestrian" speed="7.85" length="4.53" width="3.50" shape="239.88,228.06 242.01,226.79 243.45,225.33"/>
        <lane id=":rs_1_1" index="1" disallow="pedestrian" speed="8.72" length="5.64" width="3.50" shape="239.88,228.06 243.54,226.18 244.81,225.33"/>
    </edge>
    <edge id=":rs_3" function="internal">
        <lane id=":rs_3_0" index="0" disallow="pedestrian" speed="8.33" length="20.90" width="4.50" shape="239.88,228.06 244.94,226.29 250.00,225.70 255.06,226.29 260.12,228.06"/>
    </edge>
    <edge id=":rs_4" function="internal">
        <lane id=":rs_4_0" index="0" disallow="pedestrian" speed="7.85" length="4.27" width="3.50" shape="243.45,225.33 243.53,225.24 244.45,223.42 244.75,221.33"/>
        <lane id=":rs_4_1" index="1" disallow="pedestrian" speed="8.72" length="5.44" width="3.50" shape="244.81,225.33 246.16,224.43 247.73,222.81 248.25,221.33"/>
    </edge>
    <edge id=":rs_c0" function="crossing" crossingEdges="rs_xs xs_rs">
        <lane id=":rs_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="243.00,223.33 257.00,223.33" outlineShape="242.90,221.33 257.00,221.33 257.11,222.23 257.45,223.09 258.02,223.90 258.81,224.65 259.78,225.33 240.22,225.33 241.19,224.65 241.98,223.90 242.55,223.09 242.89,222.23"/>
    </edge>
    <edge id=":rs_w0" function="walkingarea">
        <lane id=":rs_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="260.03,225.54 260.88,223.72 259.00,221.33 257.00,221.33 257.11,222.23 257.45,223.09 258.02,223.90 258.81,224.65 259.82,225.36"/>
    </edge>
    <edge id=":rs_w1" function="walkingarea">
        <lane id=":rs_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="243.00,221.33 241.00,221.33 239.12,223.72 239.97,225.54 240.18,225.36 241.19,224.65 241.98,223.90 242.55,223.09 242.89,222.23"/>
    </edge>
    <edge id=":rw_0" function="internal">
        <lane id=":rw_0_0" index="0" disallow="pedestrian" speed="7.85" length="4.53" width="3.50" shape="228.06,260.12 226.79,257.99 225.33,256.55"/>
        <lane id=":rw_0_1" index="1" disallow="pedestrian" speed="8.72" length="5.64" width="3.50" shape="228.06,260.12 226.18,256.46 225.33,255.19"/>
    </edge>
    <edge id=":rw_2" function="internal">
        <lane id=":rw_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.90" width="4.50" shape="228.06,260.12 226.29,255.06 225.70,250.00 226.29,244.94 228.06,239.88"/>
    </edge>
    <edge id=":rw_4" function="internal">
        <lane id=":rw_4_0" index="0" disallow="pedestrian" speed="7.85" length="4.27" width="3.50" shape="225.33,256.55 225.24,256.47 223.42,255.55 221.33,255.25"/>
        <lane id=":rw_4_1" index="1" disallow="pedestrian" speed="8.72" length="5.44" width="3.50" shape="225.33,255.19 224.43,253.84 222.81,252.27 221.33,251.75"/>
    </edge>
    <edge id=":rw_3" function="internal">
        <lane id=":rw_3_0" index="0" disallow="pedestrian" speed="7.76" length="8.80" width="4.50" shape="221.33,244.75 223.42,244.45 225.24,243.53 226.79,242.01 228.06,239.88"/>
    </edge>
    <edge id=":rw_c0" function="crossing" crossingEdges="rw_jw jw_rw">
        <lane id=":rw_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="223.33,257.00 223.33,243.00" outlineShape="221.33,257.00 221.33,242.90 222.23,242.89 223.09,242.55 223.90,241.98 224.65,241.19 225.33,240.22 225.33,259.78 224.65,258.81 223.90,258.02 223.09,257.45 222.23,257.11"/>
    </edge>
    <edge id=":rw_w0" function="walkingarea">
        <lane id=":rw_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="221.33,257.00 221.33,259.00 223.72,260.88 225.54,260.03 225.36,259.82 224.65,258.81 223.90,258.02 223.09,257.45 222.23,257.11"/>
    </edge>
    <edge id=":rw_w1" function="walkingarea">
        <lane id=":rw_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="225.54,239.97 223.72,239.12 221.33,241.00 221.33,243.00 222.23,242.89 223.09,242.55 223.90,241.98 224.65,241.19 225.36,240.18"/>
    </edge>
    <edge id=":xn_0" function="internal">
        <lane id=":xn_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="244.75,367.50 244.39,364.98 243.31,363.19 243.00,363.00"/>
    </edge>
    <edge id=":xn_1" function="internal">
        <lane id=":xn_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="244.75,367.50 244.75,352.50"/>
        <lane id=":xn_1_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="248.25,367.50 248.25,352.50"/>
    </edge>
    <edge id=":xn_3" function="internal">
        <lane id=":xn_3_0" index="0" disallow="pedestrian" speed="8.93" length="4.12" width="3.50" shape="248.25,367.50 249.05,363.45"/>
    </edge>
    <edge id=":xn_14" function="internal">
        <lane id=":xn_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="243.00,363.00 241.52,362.11 239.00,361.75"/>
    </edge>
    <edge id=":xn_15" function="internal">
        <lane id=":xn_15_0" index="0" disallow="pedestrian" speed="8.93" length="13.70" width="3.50" shape="249.05,363.45 251.44,360.56 255.42,358.83 261.00,358.25"/>
    </edge>
    <edge id=":xn_4" function="internal">
        <lane id=":xn_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="261.00,361.75 258.48,362.11 256.69,363.19 256.50,363.50"/>
    </edge>
    <edge id=":xn_5" function="internal">
        <lane id=":xn_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="261.00,361.75 239.00,361.75"/>
    </edge>
    <edge id=":xn_6" function="internal">
        <lane id=":xn_6_0" index="0" disallow="pedestrian" speed="8.93" length="6.20" width="3.50" shape="261.00,361.75 255.42,361.17 254.88,360.94"/>
    </edge>
    <edge id=":xn_16" function="internal">
        <lane id=":xn_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="256.50,363.50 255.61,364.98 255.25,367.50"/>
    </edge>
    <edge id=":xn_17" function="internal">
        <lane id=":xn_17_0" index="0" disallow="pedestrian" speed="8.93" length="11.63" width="3.50" shape="254.88,360.94 251.44,359.44 249.05,356.55 248.25,352.50"/>
    </edge>
    <edge id=":xn_7" function="internal">
        <lane id=":xn_7_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="255.25,352.50 255.61,355.02 256.69,356.81 257.00,357.00"/>
    </edge>
    <edge id=":xn_8" function="internal">
        <lane id=":xn_8_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="255.25,352.50 255.25,367.50"/>
        <lane id=":xn_8_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="251.75,352.50 251.75,367.50"/>
    </edge>
    <edge id=":xn_10" function="internal">
        <lane id=":xn_10_0" index="0" disallow="pedestrian" speed="8.93" length="4.12" width="3.50" shape="251.75,352.50 250.95,356.55"/>
    </edge>
    <edge id=":xn_18" function="internal">
        <lane id=":xn_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="257.00,357.00 258.48,357.89 261.00,358.25"/>
    </edge>
    <edge id=":xn_19" function="internal">
        <lane id=":xn_19_0" index="0" disallow="pedestrian" speed="8.93" length="13.70" width="3.50" shape="250.95,356.55 248.56,359.44 244.58,361.17 239.00,361.75"/>
    </edge>
    <edge id=":xn_11" function="internal">
        <lane id=":xn_11_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="239.00,358.25 241.52,357.89 243.31,356.81 243.50,356.50"/>
    </edge>
    <edge id=":xn_12" function="internal">
        <lane id=":xn_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="239.00,358.25 261.00,358.25"/>
    </edge>
    <edge id=":xn_13" function="internal">
        <lane id=":xn_13_0" index="0" disallow="pedestrian" speed="8.93" length="6.20" width="3.50" shape="239.00,358.25 244.58,358.83 245.12,359.06"/>
    </edge>
    <edge id=":xn_20" function="internal">
        <lane id=":xn_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="243.50,356.50 244.39,355.02 244.75,352.50"/>
    </edge>
    <edge id=":xn_21" function="internal">
        <lane id=":xn_21_0" index="0" disallow="pedestrian" speed="8.93" length="11.63" width="3.50" shape="245.12,359.06 248.56,360.56 250.95,363.45 251.75,367.50"/>
    </edge>
    <edge id=":xn_c0" function="crossing" crossingEdges="xn_jn jn_xn">
        <lane id=":xn_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="257.00,365.50 243.00,365.50" outlineShape="257.00,367.50 242.90,367.50 239.00,363.50 239.00,365.50 241.00,367.50 243.00,367.50 239.00,363.50 261.00,363.50 259.78,363.61 258.78,363.94 258.00,364.50 257.44,365.28 257.11,366.28"/>
    </edge>
    <edge id=":xn_c1" function="crossing" crossingEdges="xn_mne mne_xn">
        <lane id=":xn_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="259.00,356.50 259.00,363.50" outlineShape="261.00,356.50 261.00,363.50 257.00,367.50 259.00,367.50 261.00,365.50 261.00,363.50 257.00,367.50 257.00,352.50 257.11,353.72 257.44,354.72 258.00,355.50 258.78,356.06 259.78,356.39"/>
    </edge>
    <edge id=":xn_c2" function="crossing" crossingEdges="xn_rn rn_xn">
        <lane id=":xn_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="243.00,354.50 257.00,354.50" outlineShape="242.90,352.50 257.00,352.50 261.00,356.50 261.00,354.50 259.00,352.50 257.00,352.50 261.00,356.50 239.00,356.50 240.22,356.39 241.22,356.06 242.00,355.50 242.56,354.72 242.89,353.72"/>
    </edge>
    <edge id=":xn_c3" function="crossing" crossingEdges="xn_mnw mnw_xn">
        <lane id=":xn_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="241.00,363.50 241.00,356.50" outlineShape="239.00,363.50 239.00,356.50 243.00,352.50 241.00,352.50 239.00,354.50 239.00,356.50 243.00,352.50 243.00,367.50 242.89,366.28 242.56,365.28 242.00,364.50 241.22,363.94 240.22,363.61"/>
    </edge>
    <edge id=":xn_w0" function="walkingarea">
        <lane id=":xn_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="239.00,363.50 239.00,365.50 241.00,367.50 243.00,367.50 242.89,366.28 242.56,365.28 242.00,364.50 241.22,363.94 240.22,363.61"/>
    </edge>
    <edge id=":xn_w1" function="walkingarea">
        <lane id=":xn_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="257.00,367.50 259.00,367.50 261.00,365.50 261.00,363.50 259.78,363.61 258.78,363.94 258.00,364.50 257.44,365.28 257.11,366.28"/>
    </edge>
    <edge id=":xn_w2" function="walkingarea">
        <lane id=":xn_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="261.00,356.50 261.00,354.50 259.00,352.50 257.00,352.50 257.11,353.72 257.44,354.72 258.00,355.50 258.78,356.06 259.78,356.39"/>
    </edge>
    <edge id=":xn_w3" function="walkingarea">
        <lane id=":xn_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="243.00,352.50 241.00,352.50 239.00,354.50 239.00,356.50 240.22,356.39 241.22,356.06 242.00,355.50 242.56,354.72 242.89,353.72"/>
    </edge>
    <edge id=":xs_0" function="internal">
        <lane id=":xs_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="244.75,147.50 244.39,144.98 243.31,143.19 241.52,142.11 239.00,141.75"/>
    </edge>
    <edge id=":xs_1" function="internal">
        <lane id=":xs_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="244.75,147.50 244.75,132.50"/>
        <lane id=":xs_1_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="248.25,147.50 248.25,132.50"/>
    </edge>
    <edge id=":xs_3" function="internal">
        <lane id=":xs_3_0" index="0" disallow="pedestrian" speed="8.93" length="17.83" width="3.50" shape="248.25,147.50 249.05,143.45 251.44,140.56 255.42,138.83 261.00,138.25"/>
    </edge>
    <edge id=":xs_4" function="internal">
        <lane id=":xs_4_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="261.00,141.75 258.48,142.11 256.69,143.19 255.61,144.98 255.25,147.50"/>
    </edge>
    <edge id=":xs_5" function="internal">
        <lane id=":xs_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="261.00,141.75 239.00,141.75"/>
    </edge>
    <edge id=":xs_6" function="internal">
        <lane id=":xs_6_0" index="0" disallow="pedestrian" speed="8.93" length="17.83" width="3.50" shape="261.00,141.75 255.42,141.17 251.44,139.44 249.05,136.55 248.25,132.50"/>
    </edge>
    <edge id=":xs_7" function="internal">
        <lane id=":xs_7_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="255.25,132.50 255.61,135.02 256.69,136.81 258.48,137.89 261.00,138.25"/>
    </edge>
    <edge id=":xs_8" function="internal">
        <lane id=":xs_8_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="255.25,132.50 255.25,147.50"/>
        <lane id=":xs_8_1" index="1" disallow="pedestrian" speed="13.89" length="15.00" width="3.50" shape="251.75,132.50 251.75,147.50"/>
    </edge>
    <edge id=":xs_10" function="internal">
        <lane id=":xs_10_0" index="0" disallow="pedestrian" speed="8.93" length="17.83" width="3.50" shape="251.75,132.50 250.95,136.55 248.56,139.44 244.58,141.17 239.00,141.75"/>
    </edge>
    <edge id=":xs_11" function="internal">
        <lane id=":xs_11_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="239.00,138.25 241.52,137.89 243.31,136.81 244.39,135.02 244.75,132.50"/>
    </edge>
    <edge id=":xs_12" function="internal">
        <lane id=":xs_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" width="3.50" shape="239.00,138.25 261.00,138.25"/>
    </edge>
    <edge id=":xs_13" function="internal">
        <lane id=":xs_13_0" index="0" disallow="pedestrian" speed="8.93" length="17.83" width="3.50" shape="239.00,138.25 244.58,138.83 248.56,140.56 250.95,143.45 251.75,147.50"/>
    </edge>
    <edge id=":xs_c0" function="crossing" crossingEdges="xs_rs rs_xs">
        <lane id=":xs_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="257.00,145.50 243.00,145.50" outlineShape="257.00,147.50 242.90,147.50 239.00,143.50 239.00,145.50 241.00,147.50 243.00,147.50 239.00,143.50 261.00,143.50 259.78,143.61 258.78,143.94 258.00,144.50 257.44,145.28 257.11,146.28"/>
    </edge>
    <edge id=":xs_c1" function="crossing" crossingEdges="xs_mse mse_xs">
        <lane id=":xs_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="259.00,136.50 259.00,143.50" outlineShape="261.00,136.40 261.00,143.60 257.00,147.50 259.00,147.50 261.00,145.50 261.00,143.50 257.00,147.50 257.00,132.50 257.11,133.72 257.44,134.72 258.00,135.50 258.78,136.06 259.78,136.39"/>
    </edge>
    <edge id=":xs_c2" function="crossing" crossingEdges="xs_js js_xs">
        <lane id=":xs_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="243.00,134.50 257.00,134.50" outlineShape="242.90,132.50 257.00,132.50 261.00,136.50 261.00,134.50 259.00,132.50 257.00,132.50 261.00,136.50 239.00,136.50 240.22,136.39 241.22,136.06 242.00,135.50 242.56,134.72 242.89,133.72"/>
    </edge>
    <edge id=":xs_c3" function="crossing" crossingEdges="xs_msw msw_xs">
        <lane id=":xs_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="241.00,143.50 241.00,136.50" outlineShape="239.00,143.60 239.00,136.40 243.00,132.50 241.00,132.50 239.00,134.50 239.00,136.50 243.00,132.50 243.00,147.50 242.89,146.28 242.56,145.28 242.00,144.50 241.22,143.94 240.22,143.61"/>
    </edge>
    <edge id=":xs_w0" function="walkingarea">
        <lane id=":xs_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="239.00,143.50 239.00,145.50 241.00,147.50 243.00,147.50 242.89,146.28 242.56,145.28 242.00,144.50 241.22,143.94 240.22,143.61"/>
    </edge>
    <edge id=":xs_w1" function="walkingarea">
        <lane id=":xs_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="257.00,147.50 259.00,147.50 261.00,145.50 261.00,143.50 259.78,143.61 258.78,143.94 258.00,144.50 257.44,145.28 257.11,146.28"/>
    </edge>
    <edge id=":xs_w2" function="walkingarea">
        <lane id=":xs_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="261.00,136.50 261.00,134.50 259.00,132.50 257.00,132.50 257.11,133.72 257.44,134.72 258.00,135.50 258.78,136.06 259.78,136.39"/>
    </edge>
    <edge id=":xs_w3" function="walkingarea">
        <lane id=":xs_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="243.00,132.50 241.00,132.50 239.00,134.50 239.00,136.50 240.22,136.39 241.22,136.06 242.00,135.50 242.56,134.72 242.89,133.72"/>
    </edge>

    <edge id="je_mne" from="je" to="mne" priority="3" shape="450.00,250.00 449.31,266.62 447.24,283.12 443.80,299.40 439.03,315.33 432.94,330.82 425.60,345.74 417.03,360.00">
        <lane id="je_mne_0" index="0" allow="pedestrian" speed="13.89" length="101.66" width="2.00" shape="454.03,261.41 453.80,266.99 451.68,283.87 448.16,300.51 443.29,316.80 437.06,332.64 429.55,347.90 423.52,357.94"/>
        <lane id="je_mne_1" index="1" disallow="pedestrian" speed="13.89" length="101.66" width="3.50" shape="451.28,261.30 451.06,266.77 448.97,283.41 445.50,299.83 440.69,315.90 434.54,331.53 427.14,346.58 421.16,356.52"/>
    </edge>
    <edge id="je_mse" from="je" to="mse" priority="3" shape="450.00,250.00 449.31,233.38 447.24,216.88 443.80,200.60 439.03,184.67 432.94,169.18 425.60,154.26 417.03,140.00">
        <lane id="je_mse_0" index="0" allow="pedestrian" speed="13.89" length="98.53" width="2.00" shape="445.04,238.96 444.82,233.75 442.80,217.63 439.44,201.71 434.77,186.14 428.82,171.00 421.65,156.42 415.81,146.70"/>
        <lane id="je_mse_1" index="1" disallow="pedestrian" speed="13.89" length="98.53" width="3.50" shape="447.79,238.85 447.56,233.53 445.51,217.17 442.10,201.03 437.37,185.24 431.34,169.89 424.06,155.10 418.16,145.28"/>
    </edge>
    <edge id="je_re" from="je" to="re" priority="2">
        <lane id="je_re_0" index="0" allow="pedestrian" speed="13.89" length="163.45" width="2.00" shape="442.12,258.00 278.67,258.00"/>
        <lane id="je_re_1" index="1" disallow="pedestrian" speed="13.89" length="163.45" width="3.50" shape="442.12,255.25 278.67,255.25"/>
        <lane id="je_re_2" index="2" disallow="pedestrian" speed="13.89" length="163.45" width="3.50" shape="442.12,251.75 278.67,251.75"/>
    </edge>
    <edge id="jn_mne" from="jn" to="mne" priority="3" shape="250.00,450.00 266.46,449.32 282.80,447.29 298.92,443.92 314.71,439.24 330.06,433.28 344.87,426.07 359.03,417.67 372.46,408.13 385.05,397.52 396.73,385.90 407.42,373.37 417.03,360.00">
        <lane id="jn_mne_0" index="0" allow="pedestrian" speed="13.89" length="170.83" width="2.00" shape="261.04,445.04 266.09,444.83 282.06,442.85 297.82,439.55 313.25,434.98 328.26,429.15 342.73,422.11 356.57,413.89 369.70,404.57 382.01,394.20 393.43,382.84 403.88,370.59 405.95,367.71"/>
        <lane id="jn_mne_1" index="1" disallow="pedestrian" speed="13.89" length="170.83" width="3.50" shape="261.15,447.79 266.32,447.57 282.51,445.56 298.49,442.22 314.14,437.58 329.36,431.67 344.04,424.53 358.08,416.20 371.39,406.75 383.87,396.23 395.45,384.71 406.04,372.29 408.18,369.31"/>
    </edge>
    <edge id="jn_mnw" from="jn" to="mnw" priority="3" shape="250.00,450.00 233.54,449.32 217.20,447.29 201.08,443.92 185.29,439.24 169.94,433.28 155.13,426.07 140.97,417.67 127.54,408.13 114.95,397.52 103.27,385.90 92.58,373.37 82.97,360.00">
        <lane id="jn_mnw_0" index="0" allow="pedestrian" speed="13.89" length="176.50" width="2.00" shape="238.59,454.03 233.17,453.81 216.46,451.73 199.98,448.29 183.83,443.50 168.14,437.41 152.99,430.03 138.51,421.45 124.78,411.69 111.91,400.84 99.97,388.96 89.04,376.15 86.74,372.96"/>
        <lane id="jn_mnw_1" index="1" disallow="pedestrian" speed="13.89" length="176.50" width="3.50" shape="238.70,451.28 233.40,451.07 216.91,449.02 200.65,445.62 184.72,440.90 169.24,434.89 154.30,427.61 140.02,419.14 126.47,409.51 113.77,398.81 101.99,387.09 91.20,374.45 88.98,371.36"/>
    </edge>
    <edge id="jn_xn" from="jn" to="xn" priority="1">
        <lane id="jn_xn_0" index="0" allow="pedestrian" speed="13.89" length="74.62" width="2.00" shape="242.00,442.12 242.00,367.50"/>
        <lane id="jn_xn_1" index="1" disallow="pedestrian" speed="13.89" length="74.62" width="3.50" shape="244.75,442.12 244.75,367.50"/>
        <lane id="jn_xn_2" index="2" disallow="pedestrian" speed="13.89" length="74.62" width="3.50" shape="248.25,442.12 248.25,367.50"/>
    </edge>
    <edge id="js_mse" from="js" to="mse" priority="3" shape="250.00,50.00 266.46,50.68 282.80,52.71 298.92,56.08 314.71,60.76 330.06,66.72 344.87,73.93 359.03,82.33 372.46,91.87 385.05,102.48 396.73,114.10 407.42,126.63 417.03,140.00">
        <lane id="js_mse_0" index="0" allow="pedestrian" speed="13.89" length="176.50" width="2.00" shape="261.41,45.97 266.83,46.19 283.54,48.27 300.02,51.71 316.17,56.50 331.86,62.59 347.01,69.97 361.49,78.55 375.22,88.31 388.09,99.16 400.03,111.04 410.96,123.85 413.26,127.04"/>
        <lane id="js_mse_1" index="1" disallow="pedestrian" speed="13.89" length="176.50" width="3.50" shape="261.30,48.72 266.60,48.93 283.09,50.98 299.35,54.38 315.28,59.10 330.76,65.11 345.70,72.39 359.98,80.86 373.53,90.49 386.23,101.19 398.01,112.91 408.80,125.55 411.02,128.64"/>
    </edge>
    <edge id="js_msw" from="js" to="msw" priority="3" shape="250.00,50.00 233.54,50.68 217.20,52.71 201.08,56.08 185.29,60.76 169.94,66.72 155.13,73.93 140.97,82.33 127.54,91.87 114.95,102.48 103.27,114.10 92.58,126.63 82.97,140.00">
        <lane id="js_msw_0" index="0" allow="pedestrian" speed="13.89" length="170.83" width="2.00" shape="238.96,54.96 233.91,55.17 217.94,57.15 202.18,60.45 186.75,65.02 171.74,70.85 157.27,77.89 143.43,86.11 130.30,95.43 117.99,105.80 106.57,117.16 96.12,129.41 94.05,132.29"/>
        <lane id="js_msw_1" index="1" disallow="pedestrian" speed="13.89" length="170.83" width="3.50" shape="238.85,52.21 233.68,52.43 217.49,54.44 201.51,57.78 185.86,62.42 170.64,68.33 155.96,75.47 141.92,83.80 128.61,93.25 116.13,103.77 104.55,115.29 93.96,127.71 91.82,130.69"/>
    </edge>
    <edge id="js_xs" from="js" to="xs" priority="2">
        <lane id="js_xs_0" index="0" allow="pedestrian" speed="13.89" length="74.62" width="2.00" shape="258.00,57.88 258.00,132.50"/>
        <lane id="js_xs_1" index="1" disallow="pedestrian" speed="13.89" length="74.62" width="3.50" shape="255.25,57.88 255.25,132.50"/>
        <lane id="js_xs_2" index="2" disallow="pedestrian" speed="13.89" length="74.62" width="3.50" shape="251.75,57.88 251.75,132.50"/>
    </edge>
    <edge id="jw_mnw" from="jw" to="mnw" priority="3" shape="50.00,250.00 50.69,266.62 52.76,283.12 56.20,299.40 60.97,315.33 67.06,330.82 74.40,345.74 82.97,360.00">
        <lane id="jw_mnw_0" index="0" allow="pedestrian" speed="13.89" length="98.53" width="2.00" shape="54.96,261.04 55.18,266.25 57.20,282.37 60.56,298.29 65.23,313.86 71.18,329.00 78.35,343.58 84.19,353.30"/>
        <lane id="jw_mnw_1" index="1" disallow="pedestrian" speed="13.89" length="98.53" width="3.50" shape="52.21,261.15 52.44,266.47 54.49,282.83 57.90,298.97 62.63,314.76 68.66,330.11 75.94,344.90 81.84,354.72"/>
    </edge>
    <edge id="jw_msw" from="jw" to="msw" priority="3" shape="50.00,250.00 50.69,233.38 52.76,216.88 56.20,200.60 60.97,184.67 67.06,169.18 74.40,154.26 82.97,140.00">
        <lane id="jw_msw_0" index="0" allow="pedestrian" speed="13.89" length="101.66" width="2.00" shape="45.97,238.59 46.20,233.01 48.32,216.13 51.84,199.49 56.71,183.20 62.94,167.36 70.45,152.10 76.48,142.06"/>
        <lane id="jw_msw_1" index="1" disallow="pedestrian" speed="13.89" length="101.66" width="3.50" shape="48.72,238.70 48.94,233.23 51.03,216.59 54.50,200.17 59.31,184.10 65.46,168.47 72.86,153.42 78.84,143.48"/>
    </edge>
    <edge id="jw_rw" from="jw" to="rw" priority="2">
        <lane id="jw_rw_0" index="0" allow="pedestrian" speed="13.89" length="163.45" width="2.00" shape="57.88,242.00 221.33,242.00"/>
        <lane id="jw_rw_1" index="1" disallow="pedestrian" speed="13.89" length="163.45" width="3.50" shape="57.88,244.75 221.33,244.75"/>
        <lane id="jw_rw_2" index="2" disallow="pedestrian" speed="13.89" length="163.45" width="3.50" shape="57.88,248.25 221.33,248.25"/>
    </edge>
    <edge id="mne_je" from="mne" to="je" priority="3" shape="417.03,360.00 425.60,345.74 432.94,330.82 439.03,315.33 443.80,299.40 447.24,283.12 449.31,266.62 450.00,250.00">
        <lane id="mne_je_0" index="0" allow="pedestrian" speed="13.89" length="98.53" width="2.00" shape="415.81,353.30 421.65,343.58 428.82,329.00 434.77,313.86 439.44,298.29 442.80,282.37 444.82,266.25 445.04,261.04"/>
        <lane id="mne_je_1" index="1" disallow="pedestrian" speed="13.89" length="98.53" width="3.50" shape="418.16,354.72 424.06,344.90 431.34,330.11 437.37,314.76 442.10,298.97 445.51,282.83 447.56,266.47 447.79,261.15"/>
    </edge>
    <edge id="mne_jn" from="mne" to="jn" priority="3" shape="417.03,360.00 407.42,373.37 396.73,385.90 385.05,397.52 372.46,408.13 359.03,417.67 344.87,426.07 330.06,433.28 314.71,439.24 298.92,443.92 282.80,447.29 266.46,449.32 250.00,450.00">
        <lane id="mne_jn_0" index="0" allow="pedestrian" speed="13.89" length="176.50" width="2.00" shape="413.26,372.96 410.96,376.15 400.03,388.96 388.09,400.84 375.22,411.69 361.49,421.45 347.01,430.03 331.86,437.41 316.17,443.50 300.02,448.29 283.54,451.73 266.83,453.81 261.41,454.03"/>
        <lane id="mne_jn_1" index="1" disallow="pedestrian" speed="13.89" length="176.50" width="3.50" shape="411.02,371.36 408.80,374.45 398.01,387.09 386.23,398.81 373.53,409.51 359.98,419.14 345.70,427.61 330.76,434.89 315.28,440.90 299.35,445.62 283.09,449.02 266.60,451.07 261.30,451.28"/>
    </edge>
    <edge id="mne_xn" from="mne" to="xn" priority="2">
        <lane id="mne_xn_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.00" shape="404.30,364.50 261.00,364.50"/>
        <lane id="mne_xn_1" index="1" disallow="pedestrian" speed="13.89" length="143.30" width="3.50" shape="404.30,361.75 261.00,361.75"/>
    </edge>
    <edge id="mnw_jn" from="mnw" to="jn" priority="3" shape="82.97,360.00 92.58,373.37 103.27,385.90 114.95,397.52 127.54,408.13 140.97,417.67 155.13,426.07 169.94,433.28 185.29,439.24 201.08,443.92 217.20,447.29 233.54,449.32 250.00,450.00">
        <lane id="mnw_jn_0" index="0" allow="pedestrian" speed="13.89" length="170.83" width="2.00" shape="94.05,367.71 96.12,370.59 106.57,382.84 117.99,394.20 130.30,404.57 143.43,413.89 157.27,422.11 171.74,429.15 186.75,434.98 202.18,439.55 217.94,442.85 233.91,444.83 238.96,445.04"/>
        <lane id="mnw_jn_1" index="1" disallow="pedestrian" speed="13.89" length="170.83" width="3.50" shape="91.82,369.31 93.96,372.29 104.55,384.71 116.13,396.23 128.61,406.75 141.92,416.20 155.96,424.53 170.64,431.67 185.86,437.58 201.51,442.22 217.49,445.56 233.68,447.57 238.85,447.79"/>
    </edge>
    <edge id="mnw_jw" from="mnw" to="jw" priority="3" shape="82.97,360.00 74.40,345.74 67.06,330.82 60.97,315.33 56.20,299.40 52.76,283.12 50.69,266.62 50.00,250.00">
        <lane id="mnw_jw_0" index="0" allow="pedestrian" speed="13.89" length="101.66" width="2.00" shape="76.48,357.94 70.45,347.90 62.94,332.64 56.71,316.80 51.84,300.51 48.32,283.87 46.20,266.99 45.97,261.41"/>
        <lane id="mnw_jw_1" index="1" disallow="pedestrian" speed="13.89" length="101.66" width="3.50" shape="78.84,356.52 72.86,346.58 65.46,331.53 59.31,315.90 54.50,299.83 51.03,283.41 48.94,266.77 48.72,261.30"/>
    </edge>
    <edge id="mnw_xn" from="mnw" to="xn" priority="2">
        <lane id="mnw_xn_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.00" shape="95.70,355.50 239.00,355.50"/>
        <lane id="mnw_xn_1" index="1" disallow="pedestrian" speed="13.89" length="143.30" width="3.50" shape="95.70,358.25 239.00,358.25"/>
    </edge>
    <edge id="mse_je" from="mse" to="je" priority="3" shape="417.03,140.00 425.60,154.26 432.94,169.18 439.03,184.67 443.80,200.60 447.24,216.88 449.31,233.38 450.00,250.00">
        <lane id="mse_je_0" index="0" allow="pedestrian" speed="13.89" length="101.66" width="2.00" shape="423.52,142.06 429.55,152.10 437.06,167.36 443.29,183.20 448.16,199.49 451.68,216.13 453.80,233.01 454.03,238.59"/>
        <lane id="mse_je_1" index="1" disallow="pedestrian" speed="13.89" length="101.66" width="3.50" shape="421.16,143.48 427.14,153.42 434.54,168.47 440.69,184.10 445.50,200.17 448.97,216.59 451.06,233.23 451.28,238.70"/>
    </edge>
    <edge id="mse_js" from="mse" to="js" priority="3" shape="417.03,140.00 407.42,126.63 396.73,114.10 385.05,102.48 372.46,91.87 359.03,82.33 344.87,73.93 330.06,66.72 314.71,60.76 298.92,56.08 282.80,52.71 266.46,50.68 250.00,50.00">
        <lane id="mse_js_0" index="0" allow="pedestrian" speed="13.89" length="170.83" width="2.00" shape="405.95,132.29 403.88,129.41 393.43,117.16 382.01,105.80 369.70,95.43 356.57,86.11 342.73,77.89 328.26,70.85 313.25,65.02 297.82,60.45 282.06,57.15 266.09,55.17 261.04,54.96"/>
        <lane id="mse_js_1" index="1" disallow="pedestrian" speed="13.89" length="170.83" width="3.50" shape="408.18,130.69 406.04,127.71 395.45,115.29 383.87,103.77 371.39,93.25 358.08,83.80 344.04,75.47 329.36,68.33 314.14,62.42 298.49,57.78 282.51,54.44 266.32,52.43 261.15,52.21"/>
    </edge>
    <edge id="mse_xs" from="mse" to="xs" priority="2">
        <lane id="mse_xs_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.00" shape="404.30,144.50 261.00,144.50"/>
        <lane id="mse_xs_1" index="1" disallow="pedestrian" speed="13.89" length="143.30" width="3.50" shape="404.30,141.75 261.00,141.75"/>
    </edge>
    <edge id="msw_js" from="msw" to="js" priority="3" shape="82.97,140.00 92.58,126.63 103.27,114.10 114.95,102.48 127.54,91.87 140.97,82.33 155.13,73.93 169.94,66.72 185.29,60.76 201.08,56.08 217.20,52.71 233.54,50.68 250.00,50.00">
        <lane id="msw_js_0" index="0" allow="pedestrian" speed="13.89" length="176.50" width="2.00" shape="86.74,127.04 89.04,123.85 99.97,111.04 111.91,99.16 124.78,88.31 138.51,78.55 152.99,69.97 168.14,62.59 183.83,56.50 199.98,51.71 216.46,48.27 233.17,46.19 238.59,45.97"/>
        <lane id="msw_js_1" index="1" disallow="pedestrian" speed="13.89" length="176.50" width="3.50" shape="88.98,128.64 91.20,125.55 101.99,112.91 113.77,101.19 126.47,90.49 140.02,80.86 154.30,72.39 169.24,65.11 184.72,59.10 200.65,54.38 216.91,50.98 233.40,48.93 238.70,48.72"/>
    </edge>
    <edge id="msw_jw" from="msw" to="jw" priority="3" shape="82.97,140.00 74.40,154.26 67.06,169.18 60.97,184.67 56.20,200.60 52.76,216.88 50.69,233.38 50.00,250.00">
        <lane id="msw_jw_0" index="0" allow="pedestrian" speed="13.89" length="98.53" width="2.00" shape="84.19,146.70 78.35,156.42 71.18,171.00 65.23,186.14 60.56,201.71 57.20,217.63 55.18,233.75 54.96,238.96"/>
        <lane id="msw_jw_1" index="1" disallow="pedestrian" speed="13.89" length="98.53" width="3.50" shape="81.84,145.28 75.94,155.10 68.66,169.89 62.63,185.24 57.90,201.03 54.49,217.17 52.44,233.53 52.21,238.85"/>
    </edge>
    <edge id="msw_xs" from="msw" to="xs" priority="2">
        <lane id="msw_xs_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.00" shape="95.70,135.50 239.00,135.50"/>
        <lane id="msw_xs_1" index="1" disallow="pedestrian" speed="13.89" length="143.30" width="3.50" shape="95.70,138.25 239.00,138.25"/>
    </edge>
    <edge id="re_je" from="re" to="je" priority="2">
        <lane id="re_je_0" index="0" allow="pedestrian" speed="13.89" length="163.45" width="2.00" shape="278.67,242.00 442.12,242.00"/>
        <lane id="re_je_1" index="1" disallow="pedestrian" speed="13.89" length="163.45" width="3.50" shape="278.67,244.75 442.12,244.75"/>
        <lane id="re_je_2" index="2" disallow="pedestrian" speed="13.89" length="163.45" width="3.50" shape="278.67,248.25 442.12,248.25"/>
    </edge>
    <edge id="re_rn" from="re" to="rn" priority="4" shape="272.00,250.00 271.67,253.82 270.67,257.52 269.05,261.00 266.85,264.14 264.14,266.85 261.00,269.05 257.52,270.67 253.82,271.67 250.00,272.00">
        <lane id="re_rn_0" index="0" allow="pedestrian" speed="8.33" length="19.40" width="2.00" shape="275.37,260.46 273.83,263.76 271.08,267.69 267.69,271.08 263.76,273.83 260.46,275.37"/>
        <lane id="re_rn_1" index="1" disallow="pedestrian" speed="8.33" length="19.40" width="4.50" shape="271.94,260.12 271.01,262.13 268.58,265.59 265.59,268.58 262.13,271.01 260.12,271.94"/>
    </edge>
    <edge id="rn_rw" from="rn" to="rw" priority="4" shape="250.00,272.00 246.18,271.67 242.48,270.67 239.00,269.05 235.86,266.85 233.15,264.14 230.95,261.00 229.33,257.52 228.33,253.82 228.00,250.00">
        <lane id="rn_rw_0" index="0" allow="pedestrian" speed="8.33" length="19.40" width="2.00" shape="239.54,275.37 236.24,273.83 232.31,271.08 228.92,267.69 226.17,263.76 224.63,260.46"/>
        <lane id="rn_rw_1" index="1" disallow="pedestrian" speed="8.33" length="19.40" width="4.50" shape="239.88,271.94 237.87,271.01 234.41,268.58 231.42,265.59 228.99,262.13 228.06,260.12"/>
    </edge>
    <edge id="rn_xn" from="rn" to="xn" priority="2">
        <lane id="rn_xn_0" index="0" allow="pedestrian" speed="13.89" length="73.83" width="2.00" shape="258.00,278.67 258.00,352.50"/>
        <lane id="rn_xn_1" index="1" disallow="pedestrian" speed="13.89" length="73.83" width="3.50" shape="255.25,278.67 255.25,352.50"/>
        <lane id="rn_xn_2" index="2" disallow="pedestrian" speed="13.89" length="73.83" width="3.50" shape="251.75,278.67 251.75,352.50"/>
    </edge>
    <edge id="rs_re" from="rs" to="re" priority="4" shape="250.00,228.00 253.82,228.33 257.52,229.33 261.00,230.95 264.14,233.15 266.85,235.86 269.05,239.00 270.67,242.48 271.67,246.18 272.00,250.00">
        <lane id="rs_re_0" index="0" allow="pedestrian" speed="8.33" length="19.40" width="2.00" shape="260.46,224.63 263.76,226.17 267.69,228.92 271.08,232.31 273.83,236.24 275.37,239.54"/>
        <lane id="rs_re_1" index="1" disallow="pedestrian" speed="8.33" length="19.40" width="4.50" shape="260.12,228.06 262.13,228.99 265.59,231.42 268.58,234.41 271.01,237.87 271.94,239.88"/>
    </edge>
    <edge id="rs_xs" from="rs" to="xs" priority="2">
        <lane id="rs_xs_0" index="0" allow="pedestrian" speed="13.89" length="73.83" width="2.00" shape="242.00,221.33 242.00,147.50"/>
        <lane id="rs_xs_1" index="1" disallow="pedestrian" speed="13.89" length="73.83" width="3.50" shape="244.75,221.33 244.75,147.50"/>
        <lane id="rs_xs_2" index="2" disallow="pedestrian" speed="13.89" length="73.83" width="3.50" shape="248.25,221.33 248.25,147.50"/>
    </edge>
    <edge id="rw_jw" from="rw" to="jw" priority="2">
        <lane id="rw_jw_0" index="0" allow="pedestrian" speed="13.89" length="163.45" width="2.00" shape="221.33,258.00 57.88,258.00"/>
        <lane id="rw_jw_1" index="1" disallow="pedestrian" speed="13.89" length="163.45" width="3.50" shape="221.33,255.25 57.88,255.25"/>
        <lane id="rw_jw_2" index="2" disallow="pedestrian" speed="13.89" length="163.45" width="3.50" shape="221.33,251.75 57.88,251.75"/>
    </edge>
    <edge id="rw_rs" from="rw" to="rs" priority="4" shape="228.00,250.00 228.33,246.18 229.33,242.48 230.95,239.00 233.15,235.86 235.86,233.15 239.00,230.95 242.48,229.33 246.18,228.33 250.00,228.00">
        <lane id="rw_rs_0" index="0" allow="pedestrian" speed="8.33" length="19.40" width="2.00" shape="224.63,239.54 226.17,236.24 228.92,232.31 232.31,228.92 236.24,226.17 239.54,224.63"/>
        <lane id="rw_rs_1" index="1" disallow="pedestrian" speed="8.33" length="19.40" width="4.50" shape="228.06,239.88 228.99,237.87 231.42,234.41 234.41,231.42 237.87,228.99 239.88,228.06"/>
    </edge>
    <edge id="xn_jn" from="xn" to="jn" priority="1">
        <lane id="xn_jn_0" index="0" allow="pedestrian" speed="13.89" length="74.62" width="2.00" shape="258.00,367.50 258.00,442.12"/>
        <lane id="xn_jn_1" index="1" disallow="pedestrian" speed="13.89" length="74.62" width="3.50" shape="255.25,367.50 255.25,442.12"/>
        <lane id="xn_jn_2" index="2" disallow="pedestrian" speed="13.89" length="74.62" width="3.50" shape="251.75,367.50 251.75,442.12"/>
    </edge>
    <edge id="xn_mne" from="xn" to="mne" priority="2">
        <lane id="xn_mne_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.00" shape="261.00,355.50 404.30,355.50"/>
        <lane id="xn_mne_1" index="1" disallow="pedestrian" speed="13.89" length="143.30" width="3.50" shape="261.00,358.25 404.30,358.25"/>
    </edge>
    <edge id="xn_mnw" from="xn" to="mnw" priority="2">
        <lane id="xn_mnw_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.00" shape="239.00,364.50 95.70,364.50"/>
        <lane id="xn_mnw_1" index="1" disallow="pedestrian" speed="13.89" length="143.30" width="3.50" shape="239.00,361.75 95.70,361.75"/>
    </edge>
    <edge id="xn_rn" from="xn" to="rn" priority="2">
        <lane id="xn_rn_0" index="0" allow="pedestrian" speed="13.89" length="73.83" width="2.00" shape="242.00,352.50 242.00,278.67"/>
        <lane id="xn_rn_1" index="1" disallow="pedestrian" speed="13.89" length="73.83" width="3.50" shape="244.75,352.50 244.75,278.67"/>
        <lane id="xn_rn_2" index="2" disallow="pedestrian" speed="13.89" length="73.83" width="3.50" shape="248.25,352.50 248.25,278.67"/>
    </edge>
    <edge id="xs_js" from="xs" to="js" priority="2">
        <lane id="xs_js_0" index="0" allow="pedestrian" speed="13.89" length="74.62" width="2.00" shape="242.00,132.50 242.00,57.88"/>
        <lane id="xs_js_1" index="1" disallow="pedestrian" speed="13.89" length="74.62" width="3.50" shape="244.75,132.50 244.75,57.88"/>
        <lane id="xs_js_2" index="2" disallow="pedestrian" speed="13.89" length="74.62" width="3.50" shape="248.25,132.50 248.25,57.88"/>
    </edge>
    <edge id="xs_mse" from="xs" to="mse" priority="2">
        <lane id="xs_mse_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.00" shape="261.00,135.50 404.30,135.50"/>
        <lane id="xs_mse_1" index="1" disallow="pedestrian" speed="13.89" length="143.30" width="3.50" shape="261.00,138.25 404.30,138.25"/>
    </edge>
    <edge id="xs_msw" from="xs" to="msw" priority="2">
        <lane id="xs_msw_0" index="0" allow="pedestrian" speed="13.89" length="143.30" width="2.00" shape="239.00,144.50 95.70,144.50"/>
        <lane id="xs_msw_1" index="1" disallow="pedestrian" speed="13.89" length="143.30" width="3.50" shape="239.00,141.75 95.70,141.75"/>
    </edge>
    <edge id="xs_rs" from="xs" to="rs" priority="2">
        <lane id="xs_rs_0" index="0" allow="pedestrian" speed="13.89" length="73.83" width="2.00" shape="258.00,147.50 258.00,221.33"/>
        <lane id="xs_rs_1" index="1" disallow="pedestrian" speed="13.89" length="73.83" width="3.50" shape="255.25,147.50 255.25,221.33"/>
        <lane id="xs_rs_2" index="2" disallow="pedestrian" speed="13.89" length="73.83" width="3.50" shape="251.75,147.50 251.75,221.33"/>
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

    <junction id="je" type="traffic_light" x="450.00" y="250.00" incLanes="mse_je_0 mse_je_1 re_je_0 re_je_1 re_je_2 mne_je_0 mne_je_1 :je_w1_0 :je_w2_0 :je_w0_0" intLanes=":je_0_0 :je_6_0 :je_7_0 :je_8_0 :je_9_0 :je_5_0 :je_c0_0 :je_c1_0 :je_c2_0" shape="455.03,238.55 444.04,239.00 443.86,240.11 443.60,240.50 443.22,240.78 442.73,240.94 442.12,241.00 442.12,259.00 443.22,259.22 443.60,259.50 443.86,259.89 444.01,260.39 444.04,261.00 455.03,261.45">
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
    <junction id="jn" type="priority_stop" x="250.00" y="450.00" incLanes="mne_jn_0 mne_jn_1 xn_jn_0 xn_jn_1 xn_jn_2 mnw_jn_0 mnw_jn_1 :jn_w1_0 :jn_w2_0 :jn_w0_0" intLanes=":jn_0_0 :jn_6_0 :jn_2_0 :jn_3_0 :jn_7_0 :jn_5_0 :jn_c0_0 :jn_c1_0 :jn_c2_0" shape="261.45,455.03 261.00,444.04 259.89,443.86 259.50,443.60 259.22,443.23 259.06,442.73 259.00,442.12 241.00,442.12 240.78,443.23 240.50,443.60 240.11,443.86 239.61,444.01 239.00,444.04 238.55,455.03">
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
    <junction id="js" type="traffic_light" x="250.00" y="50.00" incLanes="xs_js_0 xs_js_1 xs_js_2 mse_js_0 mse_js_1 msw_js_0 msw_js_1 :js_w1_0 :js_w2_0 :js_w0_0" intLanes=":js_6_0 :js_7_0 :js_8_0 :js_3_0 :js_4_0 :js_9_0 :js_c0_0 :js_c1_0 :js_c2_0" shape="241.00,57.88 259.00,57.88 259.22,56.77 259.50,56.40 259.89,56.14 260.39,55.99 261.00,55.96 261.45,44.97 238.55,44.97 239.00,55.96 240.11,56.14 240.50,56.40 240.78,56.77 240.94,57.27">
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
    <junction id="jw" type="traffic_light" x="50.00" y="250.00" incLanes="mnw_jw_0 mnw_jw_1 rw_jw_0 rw_jw_1 rw_jw_2 msw_jw_0 msw_jw_1 :jw_w1_0 :jw_w2_0 :jw_w0_0" intLanes=":jw_0_0 :jw_6_0 :jw_7_0 :jw_8_0 :jw_9_0 :jw_5_0 :jw_c0_0 :jw_c1_0 :jw_c2_0" shape="44.97,261.45 55.96,261.00 56.14,259.89 56.40,259.50 56.78,259.22 57.27,259.06 57.88,259.00 57.88,241.00 56.78,240.78 56.40,240.50 56.14,240.11 55.99,239.61 55.96,239.00 44.97,238.55">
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
    <junction id="mne" type="priority_stop" x="417.03" y="360.00" incLanes="je_mne_0 je_mne_1 xn_mne_0 xn_mne_1 jn_mne_0 jn_mne_1 :mne_w1_0 :mne_w2_0 :mne_w0_0" intLanes=":mne_0_0 :mne_6_0 :mne_2_0 :mne_3_0 :mne_7_0 :mne_5_0 :mne_c0_0 :mne_c1_0 :mne_c2_0" shape="424.38,358.45 414.95,352.79 413.31,353.74 411.77,354.07 409.76,354.31 407.27,354.45 404.30,354.50 404.30,365.50 405.28,365.68 405.51,365.91 405.56,366.22 405.44,366.63 405.14,367.12 414.07,373.54">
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
    <junction id="mnw" type="priority_stop" x="82.97" y="360.00" incLanes="jn_mnw_0 jn_mnw_1 xn_mnw_0 xn_mnw_1 jw_mnw_0 jw_mnw_1 :mnw_w1_0 :mnw_w2_0 :mnw_w0_0" intLanes=":mnw_0_0 :mnw_6_0 :mnw_2_0 :mnw_3_0 :mnw_7_0 :mnw_5_0 :mnw_c0_0 :mnw_c1_0 :mnw_c2_0" shape="85.93,373.54 94.86,367.12 94.44,366.22 94.49,365.91 94.72,365.68 95.12,365.55 95.70,365.50 95.70,354.50 92.73,354.45 90.24,354.31 88.23,354.07 86.69,353.74 85.63,353.31 85.05,352.79 75.62,358.45">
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
    <junction id="mse" type="priority_stop" x="417.03" y="140.00" incLanes="je_mse_0 je_mse_1 js_mse_0 js_mse_1 xs_mse_0 xs_mse_1 :mse_w1_0 :mse_w2_0 :mse_w0_0" intLanes=":mse_6_0 :mse_1_0 :mse_2_0 :mse_7_0 :mse_4_0 :mse_5_0 :mse_c0_0 :mse_c1_0 :mse_c2_0" shape="414.95,147.21 424.38,141.55 414.07,126.46 405.14,132.88 405.56,133.78 405.51,134.09 405.28,134.32 404.88,134.45 404.30,134.50 404.30,145.50 407.27,145.55 409.76,145.69 411.77,145.93 413.31,146.26 414.37,146.69">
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
    <junction id="msw" type="priority_stop" x="82.97" y="140.00" incLanes="xs_msw_0 xs_msw_1 js_msw_0 js_msw_1 jw_msw_0 jw_msw_1 :msw_w1_0 :msw_w2_0 :msw_w0_0" intLanes=":msw_0_0 :msw_1_0 :msw_6_0 :msw_3_0 :msw_4_0 :msw_7_0 :msw_c0_0 :msw_c1_0 :msw_c2_0" shape="95.70,145.50 95.70,134.50 94.72,134.32 94.49,134.09 94.44,133.78 94.56,133.37 94.86,132.88 85.93,126.46 75.62,141.55 85.05,147.21 86.69,146.26 88.23,145.93 90.24,145.69 92.73,145.55">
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
    <junction id="re" type="priority" x="272.00" y="250.00" incLanes="je_re_0 je_re_1 je_re_2 rs_re_0 rs_re_1 :re_w1_0" intLanes=":re_0_0 :re_4_0 :re_4_1 :re_3_0 :re_c0_0" shape="278.67,259.00 278.67,241.00 277.75,240.83 277.35,240.61 277.00,240.31 276.69,239.92 276.42,239.44 269.57,240.12 270.85,243.41 271.62,246.71 271.87,250.00 271.62,253.29 270.85,256.59 269.57,259.88 276.42,260.56 277.00,259.69 277.35,259.39 277.75,259.17 278.19,259.04">
        <request index="0" response="01000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00001" foes="00111" cont="0"/>
    </junction>
    <junction id="rn" type="priority" x="250.00" y="272.00" incLanes="xn_rn_0 xn_rn_1 xn_rn_2 re_rn_0 re_rn_1 :rn_w1_0" intLanes=":rn_0_0 :rn_4_0 :rn_4_1 :rn_3_0 :rn_c0_0" shape="241.00,278.67 259.00,278.67 259.17,277.75 259.39,277.35 259.69,277.00 260.08,276.69 260.56,276.42 259.88,269.57 256.59,270.85 253.29,271.62 250.00,271.87 246.71,271.62 243.41,270.85 240.12,269.57 239.44,276.42 240.31,277.00 240.61,277.35 240.83,277.75 240.96,278.19">
        <request index="0" response="01000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00001" foes="00111" cont="0"/>
    </junction>
    <junction id="rs" type="priority" x="250.00" y="228.00" incLanes="xs_rs_0 xs_rs_1 xs_rs_2 rw_rs_0 rw_rs_1 :rs_w1_0" intLanes=":rs_0_0 :rs_4_0 :rs_4_1 :rs_3_0 :rs_c0_0" shape="259.88,230.43 260.56,223.58 259.69,223.00 259.39,222.65 259.17,222.25 259.04,221.81 259.00,221.33 241.00,221.33 240.83,222.25 240.61,222.65 240.31,223.00 239.92,223.31 239.44,223.58 240.12,230.43 243.41,229.15 246.71,228.38 250.00,228.13 253.29,228.38 256.59,229.15">
        <request index="0" response="01000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00001" foes="00111" cont="0"/>
    </junction>
    <junction id="rw" type="priority" x="228.00" y="250.00" incLanes="rn_rw_0 rn_rw_1 jw_rw_0 jw_rw_1 jw_rw_2 :rw_w0_0" intLanes=":rw_4_0 :rw_4_1 :rw_2_0 :rw_3_0 :rw_c0_0" shape="223.58,260.56 230.43,259.88 229.15,256.59 228.38,253.29 228.13,250.00 228.38,246.71 229.15,243.41 230.43,240.12 223.58,239.44 223.00,240.31 222.65,240.61 222.25,240.83 221.81,240.96 221.33,241.00 221.33,259.00 222.25,259.17 222.65,259.39 223.00,259.69 223.31,260.08">
        <request index="0" response="10000" foes="10000" cont="1"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="00000" foes="01000" cont="0"/>
        <request index="3" response="00100" foes="10100" cont="0"/>
        <request index="4" response="01000" foes="01011" cont="0"/>
    </junction>
    <junction id="xn" type="traffic_light" x="250.00" y="360.00" incLanes="jn_xn_0 jn_xn_1 jn_xn_2 mne_xn_0 mne_xn_1 rn_xn_0 rn_xn_1 rn_xn_2 mnw_xn_0 mnw_xn_1 :xn_w1_0 :xn_w2_0 :xn_w3_0 :xn_w0_0" intLanes=":xn_14_0 :xn_1_0 :xn_1_1 :xn_15_0 :xn_16_0 :xn_5_0 :xn_17_0 :xn_18_0 :xn_8_0 :xn_8_1 :xn_19_0 :xn_20_0 :xn_12_0 :xn_21_0 :xn_c0_0 :xn_c1_0 :xn_c2_0 :xn_c3_0" shape="241.00,367.50 259.00,367.50 259.22,366.39 259.50,366.00 259.89,365.72 260.39,365.56 261.00,365.50 261.00,354.50 259.89,354.28 259.50,354.00 259.22,353.61 259.06,353.11 259.00,352.50 241.00,352.50 240.78,353.61 240.50,354.00 240.11,354.28 239.61,354.44 239.00,354.50 239.00,365.50 240.11,365.72 240.50,366.00 240.78,366.39 240.94,366.89">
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
    <junction id="xs" type="allway_stop" x="250.00" y="140.00" incLanes="rs_xs_0 rs_xs_1 rs_xs_2 mse_xs_0 mse_xs_1 js_xs_0 js_xs_1 js_xs_2 msw_xs_0 msw_xs_1 :xs_w1_0 :xs_w2_0 :xs_w3_0 :xs_w0_0" intLanes=":xs_0_0 :xs_1_0 :xs_1_1 :xs_3_0 :xs_4_0 :xs_5_0 :xs_6_0 :xs_7_0 :xs_8_0 :xs_8_1 :xs_10_0 :xs_11_0 :xs_12_0 :xs_13_0 :xs_c0_0 :xs_c1_0 :xs_c2_0 :xs_c3_0" shape="241.00,147.50 259.00,147.50 259.22,146.39 259.50,146.00 259.89,145.72 260.39,145.56 261.00,145.50 261.00,134.50 259.89,134.28 259.50,134.00 259.22,133.61 259.06,133.11 259.00,132.50 241.00,132.50 240.78,133.61 240.50,134.00 240.11,134.28 239.61,134.44 239.00,134.50 239.00,145.50 240.11,145.72 240.50,146.00 240.78,146.39 240.94,146.89">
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

    <junction id=":je_6_0" type="internal" x="450.48" y="245.48" incLanes=":je_1_0 mne_je_1" intLanes=":je_3_0 :je_5_0 :je_c0_0 :je_c1_0"/>
    <junction id=":je_7_0" type="internal" x="446.70" y="242.89" incLanes=":je_2_0" intLanes=":je_5_0 :je_c0_0 :je_c1_0"/>
    <junction id=":je_8_0" type="internal" x="451.02" y="257.28" incLanes=":je_3_0" intLanes=":je_0_0 :je_1_0 :je_5_0 :je_c1_0 :je_c2_0"/>
    <junction id=":je_9_0" type="internal" x="446.12" y="256.50" incLanes=":je_4_0" intLanes=":je_c1_0 :je_c2_0"/>
    <junction id=":jn_6_0" type="internal" x="254.52" y="450.48" incLanes=":jn_1_0 mnw_jn_1" intLanes=":jn_3_0 :jn_5_0 :jn_c0_0 :jn_c1_0"/>
    <junction id=":jn_7_0" type="internal" x="243.50" y="446.12" incLanes=":jn_4_0" intLanes=":jn_c1_0 :jn_c2_0"/>
    <junction id=":js_6_0" type="internal" x="242.90" y="53.29" incLanes=":js_0_0" intLanes=":js_3_0 :js_c0_0 :js_c2_0"/>
    <junction id=":js_7_0" type="internal" x="257.28" y="48.98" incLanes=":js_1_0" intLanes=":js_3_0 :js_4_0 :js_5_0 :js_c0_0 :js_c1_0"/>
    <junction id=":js_8_0" type="internal" x="256.50" y="53.88" incLanes=":js_2_0" intLanes=":js_c0_0 :js_c1_0"/>
    <junction id=":js_9_0" type="internal" x="245.48" y="49.52" incLanes=":js_5_0 mse_js_1" intLanes=":js_1_0 :js_3_0 :js_c0_0 :js_c2_0"/>
    <junction id=":jw_6_0" type="internal" x="49.52" y="254.52" incLanes=":jw_1_0 msw_jw_1" intLanes=":jw_3_0 :jw_5_0 :jw_c0_0 :jw_c1_0"/>
    <junction id=":jw_7_0" type="internal" x="53.30" y="257.11" incLanes=":jw_2_0" intLanes=":jw_5_0 :jw_c0_0 :jw_c1_0"/>
    <junction id=":jw_8_0" type="internal" x="48.98" y="242.72" incLanes=":jw_3_0" intLanes=":jw_0_0 :jw_1_0 :jw_5_0 :jw_c1_0 :jw_c2_0"/>
    <junction id=":jw_9_0" type="internal" x="53.88" y="243.50" incLanes=":jw_4_0" intLanes=":jw_c1_0 :jw_c2_0"/>
    <junction id=":mne_6_0" type="internal" x="418.49" y="359.01" incLanes=":mne_1_0 jn_mne_1" intLanes=":mne_3_0 :mne_4_0 :mne_5_0 :mne_c0_0 :mne_c1_0"/>
    <junction id=":mne_7_0" type="internal" x="408.30" y="362.42" incLanes=":mne_4_0" intLanes=":mne_1_0 :mne_c1_0 :mne_c2_0"/>
    <junction id=":mnw_6_0" type="internal" x="85.87" y="365.50" incLanes=":mnw_1_0 jw_mnw_1" intLanes=":mnw_3_0 :mnw_4_0 :mnw_5_0 :mnw_c0_0 :mnw_c1_0"/>
    <junction id=":mnw_7_0" type="internal" x="91.70" y="358.08" incLanes=":mnw_4_0" intLanes=":mnw_1_0 :mnw_c1_0 :mnw_c2_0"/>
    <junction id=":mse_6_0" type="internal" x="408.30" y="141.92" incLanes=":mse_0_0" intLanes=":mse_3_0 :mse_c0_0 :mse_c2_0"/>
    <junction id=":mse_7_0" type="internal" x="414.13" y="134.50" incLanes=":mse_3_0 je_mse_1" intLanes=":mse_0_0 :mse_1_0 :mse_5_0 :mse_c1_0 :mse_c2_0"/>
    <junction id=":msw_6_0" type="internal" x="91.70" y="137.58" incLanes=":msw_2_0" intLanes=":msw_5_0 :msw_c0_0 :msw_c1_0"/>
    <junction id=":msw_7_0" type="internal" x="81.51" y="140.99" incLanes=":msw_5_0 js_msw_1" intLanes=":msw_1_0 :msw_2_0 :msw_3_0 :msw_c0_0 :msw_c2_0"/>
    <junction id=":re_4_0" type="internal" x="274.67" y="243.45" incLanes=":re_1_0" intLanes=":re_c0_0"/>
    <junction id=":re_4_1" type="internal" x="274.67" y="244.81" incLanes=":re_1_1" intLanes=":re_c0_0"/>
    <junction id=":rn_4_0" type="internal" x="256.55" y="274.67" incLanes=":rn_1_0" intLanes=":rn_c0_0"/>
    <junction id=":rn_4_1" type="internal" x="255.19" y="274.67" incLanes=":rn_1_1" intLanes=":rn_c0_0"/>
    <junction id=":rs_4_0" type="internal" x="243.45" y="225.33" incLanes=":rs_1_0" intLanes=":rs_c0_0"/>
    <junction id=":rs_4_1" type="internal" x="244.81" y="225.33" incLanes=":rs_1_1" intLanes=":rs_c0_0"/>
    <junction id=":rw_4_0" type="internal" x="225.33" y="256.55" incLanes=":rw_0_0" intLanes=":rw_c0_0"/>
    <junction id=":rw_4_1" type="internal" x="225.33" y="255.19" incLanes=":rw_0_1" intLanes=":rw_c0_0"/>
    <junction id=":xn_14_0" type="internal" x="243.00" y="363.00" incLanes=":xn_0_0" intLanes=":xn_5_0 :xn_10_0 :xn_c0_0 :xn_c3_0"/>
    <junction id=":xn_15_0" type="internal" x="249.05" y="363.45" incLanes=":xn_3_0 rn_xn_1 rn_xn_2" intLanes=":xn_5_0 :xn_6_0 :xn_7_0 :xn_8_0 :xn_8_1 :xn_12_0 :xn_13_0 :xn_c0_0 :xn_c1_0"/>
    <junction id=":xn_16_0" type="internal" x="256.50" y="363.50" incLanes=":xn_4_0" intLanes=":xn_8_0 :xn_8_1 :xn_13_0 :xn_c0_0 :xn_c1_0"/>
    <junction id=":xn_17_0" type="internal" x="254.88" y="360.94" incLanes=":xn_6_0 mnw_xn_1" intLanes=":xn_1_0 :xn_1_1 :xn_3_0 :xn_8_0 :xn_8_1 :xn_10_0 :xn_11_0 :xn_12_0 :xn_c1_0 :xn_c2_0"/>
    <junction id=":xn_18_0" type="internal" x="257.00" y="357.00" incLanes=":xn_7_0" intLanes=":xn_3_0 :xn_12_0 :xn_c1_0 :xn_c2_0"/>
    <junction id=":xn_19_0" type="internal" x="250.95" y="356.55" incLanes=":xn_10_0 jn_xn_1 jn_xn_2" intLanes=":xn_0_0 :xn_1_0 :xn_1_1 :xn_5_0 :xn_6_0 :xn_12_0 :xn_13_0 :xn_c2_0 :xn_c3_0"/>
    <junction id=":xn_20_0" type="internal" x="243.50" y="356.50" incLanes=":xn_11_0" intLanes=":xn_1_0 :xn_1_1 :xn_6_0 :xn_c2_0 :xn_c3_0"/>
    <junction id=":xn_21_0" type="internal" x="245.12" y="359.06" incLanes=":xn_13_0 mne_xn_1" intLanes=":xn_1_0 :xn_1_1 :xn_3_0 :xn_4_0 :xn_5_0 :xn_8_0 :xn_8_1 :xn_10_0 :xn_c0_0 :xn_c3_0"/>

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
