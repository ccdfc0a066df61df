<?xml version="1.0"?>
<!-- The paper's six index-finger muscles (Zhou, Mont, Adamovich 2.1), included from hand.xml.
     Numbers: shared/reference/model-parameters.md; [C] read from a source, [D] derived, [E] estimate.

     PATHS. The Lee et al. 2015 model's path points (S1, 2nd_Hand_Model_Mass.osim, section 3) [C].
     Points the Lee model puts on the humerus, ulna, radius (EDCpt at pro_sup = 0), lunate or
     capitate are on `hand` here, moved into the secondmc frame by the zero-pose offsets of
     section 1.1 [D]; each such point keeps its Lee body and coordinates in a comment. Finger
     points are on the phalanges in Lee's own body frames. Each muscle wraps over Lee's wrap
     objects as Lee's file has it (its PathWraps, methods and ranges; the objects below, section
     3.1) [C]. Wrapping changes the moment arms about the MCP at 0 / 25 deg (mm, without -> with):
     FDP 6.78 -> 8.01 / 9.90 -> 9.90, FDI_radial 3.57 -> 3.77 / 4.99 -> 5.75; FDS, EDC and EI
     keep the straight-line ones of section 4.1 over MCP 0..25 deg (their wraps touch their
     paths there, if at all, only proximal of the MCP, adding length: EDC +0.08 mm). The FDI ulnar head, which Lee's model lacks, has
     none.

     PARAMETERS. Thelen 2003 curves with the Lee legacy defaults (section 2.1; HillMuscle's
     defaults: fmax_tendon_strain 0.033, fmax_muscle_strain 0.6, kshape_active 0.5,
     kshape_passive 4, af 0.3, flen 1.8, 10 l_opt/s). Rigid tendons (what static optimization
     uses). Extrinsics: the Lee S1 set [C]. FDI: the recommended set of section 2.3 [E].

     OPERATING RANGE (rigid tendon, PIP = DIP = 0, thumb at zero): every muscle is taut over MCP
     0..25 deg with a normalised fibre length of 0.93-1.43 (tests/muscles check 0.5..1.5). -->
<handexo version="1">

  <!-- WRAP OBJECTS. Lee's seven wrap objects of the index muscles (S1 section 3.1) [C]: size,
       xyz_body_rotation and quadrant as in the Lee file. The four on Lee's lunate are on `hand`
       here, their translation moved into the secondmc frame by the lunate's zero-pose offset
       (-0.018677, 0.052674, -0.007359) of section 1.1 [D] (the wrist's frames are parallel at
       zero, so the rotation is kept); Lee's translation in the lunate is in each comment. -->
  <WrapEllipsoid name="FDS_wrap" body="hand" dimensions="0.025 0.013 0.012"
                 xyz_body_rotation="0.00837758 -0.08168141 -0.01710423"
                 translation="-0.017477 0.046974 -0.007659" quadrant="-z"/>  <!-- lunate 0.0012 -0.0057 -0.0003 -->
  <WrapEllipsoid name="FDP_wrap" body="hand" dimensions="0.025 0.013 0.012"
                 xyz_body_rotation="-1.46747284 -0.19460421 0.12182398"
                 translation="-0.020877 0.045774 -0.004159" quadrant="y"/>  <!-- lunate -0.0022 -0.0069 0.0032 -->
  <WrapEllipsoid name="Extensor_ellipse" body="hand" dimensions="0.05 0.02 0.013"
                 xyz_body_rotation="-0.25080381 0.28553587 0.23282692"
                 translation="-0.017977 0.039174 -0.002659" quadrant="z"/>  <!-- lunate 0.0007 -0.0135 0.0047 -->
  <WrapTorus name="EDCI_wrap" body="hand" inner_radius="0.009" outer_radius="0.012"
             xyz_body_rotation="1.69768176 0.08970992 0.00767945"
             translation="-0.009677 0.037774 0.013741"/>  <!-- lunate 0.009 -0.0149 0.0211 -->
  <WrapEllipsoid name="mcp2_wrap" body="hand" dimensions="0.005 0.005 0.0065"
                 xyz_body_rotation="0.84927721 -1.33552594 1.33814394"
                 translation="0.0058 -0.0294 0.0007" quadrant="-x"/>  <!-- Lee's 2ndmcp -->
  <WrapCylinder name="pip2_wrap" body="proximal_phalanx" radius="0.004" length="0.01"
                xyz_body_rotation="0.74193947 -1.47393055 0.70965087"
                translation="0.0075 -0.0407 0.0061"/>  <!-- Lee's Secondpm -->
  <WrapCylinder name="dip2_wrap" body="middle_phalanx" radius="0.003" length="0.01"
                xyz_body_rotation="0.50178216 -1.41301856 0.64734262"
                translation="0.0036 -0.0243 0.0003" quadrant="x"/>  <!-- Lee's Secondmd -->

  <!-- extensor digitorum communis, index slip (EDC2) [C]. -->
  <HillMuscle name="EDC" max_isometric_force="18.26" optimal_fiber_length="0.0700"
              tendon_slack_length="0.3220" pennation_angle="0.05236">
    <PathPoint body="hand" location="-0.042527 0.307597 -0.021368"/>  <!-- humerus 0.00065 -0.28898 0.01869 -->
    <PathPoint body="hand" location="-0.034397 0.255494 -0.017529"/>  <!-- EDCpt 0.00228 -0.03918 0.01483 -->
    <PathPoint body="hand" location="-0.021347 0.071534 0.009601"/>   <!-- radius 0.01533 -0.22314 0.04196 -->
    <PathPoint body="hand" location="0.00305 -0.02951 0.01243"/>
    <PathPoint body="proximal_phalanx" location="-0.00033 -0.00711 0.01164"/>
    <PathPoint body="proximal_phalanx" location="0.00688 -0.03872 0.01095"/>
    <PathPoint body="middle_phalanx" location="0.00186 -0.0001 0.00741"/>
    <PathPoint body="middle_phalanx" location="0.00283 -0.02489 0.00482"/>
    <PathPoint body="distal_phalanx" location="-0.00048 -0.00562 0.00345"/>
    <PathWrap wrap="EDCI_wrap" range="3 4"/>
    <PathWrap wrap="pip2_wrap" range="6 7"/>
    <PathWrap wrap="dip2_wrap" range="8 9"/>
  </HillMuscle>

  <!-- extensor indicis (EIP) [C]. -->
  <HillMuscle name="EI" max_isometric_force="21.70" optimal_fiber_length="0.0589"
              tendon_slack_length="0.1860" pennation_angle="0.10472">
    <PathPoint body="hand" location="-0.041017 0.139657 -0.015538"/>  <!-- ulna -0.00394 -0.16652 0.03682 -->
    <PathPoint body="hand" location="-0.035367 0.131487 -0.011868"/>  <!-- ulna 0.00171 -0.17469 0.04049 -->
    <PathPoint body="hand" location="-0.025917 0.066844 0.004281"/>   <!-- radius 0.01076 -0.22783 0.03664 -->
    <PathPoint body="hand" location="-0.01081 0.01528 0.00681"/>
    <PathPoint body="hand" location="0.00441 -0.02602 0.01285"/>
    <PathPoint body="proximal_phalanx" location="0.00171 -0.01033 0.00947"/>
    <PathPoint body="proximal_phalanx" location="0.00714 -0.04133 0.01413"/>
    <PathPoint body="middle_phalanx" location="0.00115 -0.00899 0.00597"/>
    <PathPoint body="middle_phalanx" location="0.00294 -0.02043 0.00377"/>
    <PathPoint body="distal_phalanx" location="0.00264 -0.01233 0.00266"/>
    <PathWrap wrap="Extensor_ellipse" method="hybrid"/>
    <PathWrap wrap="pip2_wrap" range="7 8"/>
    <PathWrap wrap="dip2_wrap" range="9 10"/>
  </HillMuscle>

  <!-- flexor digitorum superficialis, index slip (FDS2) [C]. -->
  <HillMuscle name="FDS" max_isometric_force="61.24" optimal_fiber_length="0.0835"
              tendon_slack_length="0.2750" pennation_angle="0.10472">
    <PathPoint body="hand" location="-0.043837 0.277987 -0.053728"/>  <!-- ulna -0.00676 -0.02819 -0.00137 -->
    <PathPoint body="hand" location="-0.015227 0.108444 -0.026839"/>  <!-- radius 0.02145 -0.18623 0.00552 -->
    <PathPoint body="hand" location="-0.005795 0.02396 -0.018902"/>   <!-- capitate 0.00889 -0.01366 -0.01387 -->
    <PathPoint body="hand" location="-0.00407 -0.00025 -0.00479"/>
    <PathPoint body="hand" location="0.00486 -0.01377 -0.00066"/>
    <PathPoint body="proximal_phalanx" location="0.00132 -0.00841 -0.01201"/>
    <PathPoint body="proximal_phalanx" location="0.00635 -0.03433 0.00061"/>
    <PathPoint body="middle_phalanx" location="-0.00024 -0.00881 -0.00408"/>
    <PathWrap wrap="FDS_wrap" method="hybrid"/>
    <PathWrap wrap="mcp2_wrap" method="hybrid"/>
  </HillMuscle>

  <!-- flexor digitorum profundus, index slip (FDP2) [C]. -->
  <HillMuscle name="FDP" max_isometric_force="68.27" optimal_fiber_length="0.0749"
              tendon_slack_length="0.2935" pennation_angle="0.12217">
    <PathPoint body="hand" location="-0.043547 0.274417 -0.049558"/>  <!-- ulna -0.00647 -0.03176 0.0028 -->
    <PathPoint body="hand" location="-0.015877 0.109074 -0.023209"/>  <!-- radius 0.0208 -0.1856 0.00915 -->
    <PathPoint body="hand" location="-0.005725 0.02594 -0.017152"/>   <!-- capitate 0.00896 -0.01168 -0.01212 -->
    <PathPoint body="hand" location="-0.00432 0.00663 -0.00248"/>
    <PathPoint body="hand" location="0.00411 -0.016 -0.00421"/>
    <PathPoint body="proximal_phalanx" location="0.00334 -0.02024 -0.00503"/>
    <PathPoint body="proximal_phalanx" location="0.00633 -0.03433 -0.00061"/>
    <PathPoint body="middle_phalanx" location="0.00061 -0.00881 -0.00584"/>
    <PathPoint body="middle_phalanx" location="0.00432 -0.01962 -0.00352"/>
    <PathPoint body="distal_phalanx" location="-0.0007 -0.00562 -0.00399"/>
    <PathWrap wrap="FDP_wrap" method="hybrid"/>
    <PathWrap wrap="mcp2_wrap" method="hybrid"/>
  </HillMuscle>

  <!-- First dorsal interosseous, radial head (Lee RI2). Lee's own RI2 parameters are FDS2's
       placeholders (l_ts 0.275 m on a 41 mm path: always slack), so the recommended set of
       section 2.3 [E]: l_opt 0.014 m (Wu S4 and MyoHand agree), pennation 9.2 deg (S4),
       l_ts 0.023 m (MyoHand-derived for this path). F0 [E] 50 N per head: Wu et al. model the
       FDI (their RI) as two halves of 52.95 N and MyoHand's whole RI2 has 100.27 N, so 50 N for
       each of the paper's two heads keeps the whole muscle at about 100 N. (Had the paper kept
       the Lee placeholder, each head would have 61.24 N.) Path: Lee RI2 points [C]; its first
       point is Lee's copy of FDS2-P4 (a palmar point at the 2nd metacarpal base), kept because
       l_ts was derived for this path. -->
  <HillMuscle name="FDI_radial" max_isometric_force="50" optimal_fiber_length="0.014"
              tendon_slack_length="0.023" pennation_angle_deg="9.2">
    <PathPoint body="hand" location="-0.00407 -0.00025 -0.00479"/>
    <PathPoint body="hand" location="0.00907 -0.01995 -0.00488"/>
    <PathPoint body="proximal_phalanx" location="0.00704 -0.00672 -0.00015"/>
    <PathWrap wrap="FDS_wrap" method="hybrid"/>
    <PathWrap wrap="mcp2_wrap" method="hybrid"/>
  </HillMuscle>

  <!-- First dorsal interosseous, ulnar head: the paper's addition, "from the proximal half of
       the ulnar side of the first metacarpal (thumb) to the index finger" [E, section 4.3].
       Origin option A of section 4.3 (mean of the 1mc.vtp vertices nearest the 2nd metacarpal
       over 15-35 % of the first metacarpal's length) on thumb_metacarpal, so the length depends
       on cmc_flexion and cmc_abduction; a via point at RI2-P2 on the radial side of the 2nd
       metacarpal, where the two heads of the bipennate muscle meet their common tendon; the
       insertion of the radial head (RI2-P3). MCP moment arm equals the radial head's (same last
       segment). l_opt, pennation and F0 as the radial head [E]. l_ts [E] 0.0455 m = L_MT at
       MCP 12.5 deg (0.05935 m, thumb at zero) - l_opt cos(9.2 deg), so the normalised fibre
       length is 1.0 at mid-range (1.06 at MCP 0, 0.93 at 25 deg). Over the whole thumb CMC
       range at MCP 0 it stays within 0.98..1.34: never slack. -->
  <HillMuscle name="FDI_ulnar" max_isometric_force="50" optimal_fiber_length="0.014"
              tendon_slack_length="0.0455" pennation_angle_deg="9.2">
    <PathPoint body="thumb_metacarpal" location="-0.0025 -0.006 0.0029"/>
    <PathPoint body="hand" location="0.00907 -0.01995 -0.00488"/>
    <PathPoint body="proximal_phalanx" location="0.00704 -0.00672 -0.00015"/>
  </HillMuscle>
</handexo>
