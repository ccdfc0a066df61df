<?xml version="1.0"?>
<!-- The right hand for the 1-DOF exoskeleton study (Zhou, Mont, Adamovich; shared/paper): the index
     finger and the thumb of the Lee et al. 2015 "2nd Hand" OpenSim model (SimTK hand_muscle,
     2nd_Hand_Model_Mass.osim), with six muscles (hand_muscles.xml, included at the end).
     Every number comes from shared/reference/model-parameters.md (section numbers below):
     [C] read from a source, [D] derived from [C] data, [E] estimate.
     Check it with `handexo validate models/hand.xml`.

     FRAMES. `hand` is the Lee model's secondmc frame (second metacarpal) with the forearm, wrist,
     lunate, capitate and trapezium collapsed into it at the neutral wrist (pro_sup = 0, wrist
     angles 0):  +x radial (toward the thumb), +y proximal (the fingers point along -y),
     +z dorsal (back of the hand); right hand. Ground coincides with the hand frame (welded,
     identity). In the Lee model every body frame is parallel to every other at zero pose and
     each child's origin sits at its joint centre, so a joint centre here is the sum of the Lee
     offsets into the hand frame (section 1.1) and every axis below is the Lee axis unchanged,
     except where a comment says it was negated.

     GRAVITY. The subjects held the exoskeleton's gear axes roughly along gravity (paper 2.4), and
     the gear axes are parallel to the index MCP flexion axis, which is hand +x to within 4 deg.
     So gravity lies along the hand's x axis, not in the plane of finger flexion. We take the
     forearm in its neutral, thumb-up posture (radial side up): gravity points to the ulnar side,
     along -x of the hand (and of ground), g = (-9.80665, 0, 0) m/s^2. [E: the sign; the paper
     gives the axis only.] -->
<handexo version="1">
  <!-- SHAPES. Each bone is drawn (handexo view, handexo snapshot) as a capsule between its joint
       centres, or to its tip marker [E: radii]; the shapes play no part in the dynamics. -->
  <Gravity name="gravity" acceleration="-9.80665 0 0"/>

  <!-- ==== hand: second metacarpal + forearm, welded to ground ================================
       Welded to ground, so its mass has no effect. [E] 20 g (MyoHand's secondmc placeholder,
       section 5) as a 65 mm x 5 mm rod along y (the mesh's y-extent, section 1.2). -->
  <Body name="hand" mass="0.02" center_of_mass="0 0 0" inertia="7.2e-6 2.5e-7 7.2e-6 0 0 0">
    <!-- [E] shapes, drawn only: the second metacarpal (its base to its head at the MCP), the
         carpals collapsed into this body, the trapezium under the CMC, and the palm of the
         other metacarpals as see-through soft tissue -->
    <Geometry shape="capsule" from="-0.0010 0.0330 -0.0020" to="0.0030 -0.0240 0.0030" radius="0.0045" color="0.91 0.87 0.78"/>
    <Geometry shape="ellipsoid" location="-0.0130 0.0480 -0.0080" radii="0.0220 0.0110 0.0090" color="0.91 0.87 0.78"/>
    <Geometry shape="sphere" location="0.000608 0.033051 -0.015340" radius="0.0055" color="0.91 0.87 0.78"/>
    <Geometry shape="ellipsoid" location="-0.0220 0.0050 -0.0040" radii="0.0300 0.0360 0.0110" color="0.90 0.72 0.62" opacity="0.45"/>
  </Body>
  <WeldJoint name="hand_weld" parent="ground" child="hand"/>

  <!-- ==== index finger (section 1.1) ===========================================================
       Positive flexion carries the finger palmar (-z) for all three joints [D, section 1.1].
       Masses and principal inertias: Wu et al. 2008 (S4, section 5) [C]. Rotated [D] so that
       the principal axis of the least moment (x in S4) follows the joint-to-joint vector u, the
       second (S4 y) the part of the proximal joint's flexion axis normal to u, the third (S4 z)
       their cross product [E: which transverse axis is S4's y; the two differ by <= 12 %].
       Centre of mass at 45 % of the joint-to-joint vector from the proximal joint [E]. -->

  <!-- MCP2 centre (0.003501, -0.028243, 0.003620) in secondmc [C]. Axes mcp2_flexion then
       mcp2_abduction (section 1.1) [C]; flexion 0..90 deg, abduction +-15 deg (Lee 0..1.5708,
       +-0.2618 rad). Positive abduction turns the finger radially. MCP->PIP 42.6 mm [D]. -->
  <Body name="proximal_phalanx" mass="0.0155" center_of_mass="0.00338 -0.01857 0.00330"
        inertia="2.791e-06 7.816e-07 2.765e-06 3.786e-07 -6.565e-08 3.639e-07">
    <Geometry shape="capsule" from="0 0 0" to="0.007517 -0.041273 0.007326" radius="0.0045" color="0.91 0.87 0.78"/>
  </Body>
  <TwoAxisJoint name="mcp" parent="hand" child="proximal_phalanx"
                location_in_parent="0.003501 -0.028243 0.003620"
                first_axis="0.99750615 -0.03949601 0.05849401" first_coordinate="mcp_flexion"
                first_range_min_deg="0" first_range_max_deg="90"
                second_axis="-0.05499898 0.08589897 0.99478464" second_coordinate="mcp_abduction"
                second_range_min_deg="-15" second_range_max_deg="15"/>

  <!-- PIP centre (0.007517, -0.041273, 0.007326) in proxph2, axis pm2_flexion [C]; 0..90 deg.
       PIP->DIP 25.1 mm [D]. -->
  <Body name="middle_phalanx" mass="0.00679" center_of_mass="0.00150 -0.01120 0.00055"
        inertia="4.771e-07 2.368e-07 4.531e-07 3.233e-08 -1.022e-08 9.468e-09">
    <Geometry shape="capsule" from="0 0 0" to="0.003333 -0.024888 0.001220" radius="0.0040" color="0.91 0.87 0.78"/>
  </Body>
  <PinJoint name="pip" parent="proximal_phalanx" child="middle_phalanx"
            location_in_parent="0.007517 -0.041273 0.007326"
            axis="0.96034492 0.04099800 -0.27578398" coordinate="pip_flexion"
            range_min_deg="0" range_max_deg="90"/>

  <!-- DIP centre (0.003333, -0.024888, 0.001220) in midph2, axis md2_flexion [C]; 0..90 deg.
       The distal segment runs from the DIP to MyoHand's fingertip site IFtip (0.002, -0.018, 0)
       [C, S2], 18.1 mm. -->
  <Body name="distal_phalanx" mass="0.00391" center_of_mass="0.00090 -0.00810 0"
        inertia="1.882e-07 1.05e-07 1.707e-07 9.361e-09 -3.689e-09 -4.099e-10">
    <Geometry shape="capsule" from="0 0 0" to="0.002 -0.018 0" radius="0.0035" color="0.91 0.87 0.78"/>
  </Body>
  <PinJoint name="dip" parent="middle_phalanx" child="distal_phalanx"
            location_in_parent="0.003333 -0.024888 0.001220"
            axis="0.97897731 0.07690602 -0.18891506" coordinate="dip_flexion"
            range_min_deg="0" range_max_deg="90"/>
  <Marker name="index_tip" body="distal_phalanx" location="0.002 -0.018 0"/>

  <!-- ==== thumb (section 1.3) ==================================================================
       The Lee CMC1a and CMC1b rotations are about axes through different points, so a massless
       link carries the first. Masses, centres of mass and inertias: MyoHand (S2, section 5) [C],
       in Lee-parallel frames at the joint centres, except where noted.

       SIGNS. Lee's three thumb "flexion" coordinates turn the thumb radially and dorsally, away
       from the palm and the index finger, when positive [D]: at zero pose, a unit positive rate
       moves the first metacarpal head by (+0.036, +0.017, +0.017) m/rad about CMC1a, the IP
       centre by (+0.027, +0.013, +0.005) m/rad about the thumb MCP and the thumb tip by
       (+0.016, +0.007, +0.005) m/rad about the IP (+x radial, +z dorsal); and Lee's IP range
       -75..+25 deg reads as 75 deg of flexion and 25 of hyperextension only if negative is
       flexion. So that flexion is positive here as for the index, the axes of cmc_flexion,
       thumb_mcp_flexion and thumb_ip_flexion are Lee's negated, and their ranges negated and
       swapped: the physical joint limits are unchanged. cmc_abduction keeps Lee's sign
       (positive = palmar abduction: the metacarpal head moves by (+0.004, +0.014, -0.027) m/rad). -->

  <!-- CMC1a at the trapezium origin (0.000608, 0.033051, -0.015340) in secondmc [D, section 1.1]
       (trapezium welded to the capitate at (0.015293, -0.004569, -0.010308) [C]). cmc_flexion:
       -(Lee axis); Lee range -15..45 deg becomes -45..15 deg. -->
  <Body name="thumb_cmc_link" mass="0"/>
  <PinJoint name="cmc_a" parent="hand" child="thumb_cmc_link"
            location_in_parent="0.000608 0.033051 -0.015340"
            axis="0.04239899 0.66528585 -0.74538383" coordinate="cmc_flexion"
            range_min_deg="-45" range_max_deg="15"/>

  <!-- CMC1b at (0.0072, -0.0054, -0.0025) from CMC1a [C]; cmc_abduction, Lee axis and range
       +-25 deg (0.4363 rad) [C]. First metacarpal CMC1b->MCP 35.9 mm [D]. -->
  <Body name="thumb_metacarpal" mass="0.016" center_of_mass="0.0078 -0.0147 -0.006"
        inertia="1.2e-6 7.1e-7 1.3e-6 4.7e-7 2.5e-7 -4.1e-7">
    <Geometry shape="capsule" from="0 0 0" to="0.0165 -0.0292 -0.0127" radius="0.0048" color="0.91 0.87 0.78"/>
  </Body>
  <PinJoint name="cmc_b" parent="thumb_cmc_link" child="thumb_metacarpal"
            location_in_parent="0.0072 -0.0054 -0.0025"
            axis="0.49555701 0.73173602 0.46795901" coordinate="cmc_abduction"
            range_min_deg="-25" range_max_deg="25"/>

  <!-- thumb MCP at (0.0165, -0.0292, -0.0127) in firstmc [C]; -(Lee mp_flexion axis); Lee range
       -45..40 deg becomes -40..45 deg. Proximal phalanx MCP->IP 31.1 mm [D].
       MyoHand's inertia for this segment (2.6e-7 7.1e-7 2.9e-7 1e-7 4e-8 -6e-8) violates the
       triangle inequality of a rigid body (principal 2.1e-7 + 3.2e-7 < 7.4e-7), so [E] the
       inertia is that of a uniform cylinder of MyoHand's mass, 31.1 mm long and 8 mm in radius
       (axial 2.53e-7, transverse 7.64e-7 kg m^2), its axis along MCP->IP; MyoHand's mass and
       centre of mass are kept. -->
  <Body name="thumb_proximal" mass="0.0079" center_of_mass="0.0096 -0.0163 -0.0063"
        inertia="6.607e-07 4.101e-07 7.104e-07 1.914e-07 7.464e-08 -1.381e-07">
    <Geometry shape="capsule" from="0 0 0" to="0.0140 -0.0259 -0.0101" radius="0.0042" color="0.91 0.87 0.78"/>
  </Body>
  <PinJoint name="thumb_mcp" parent="thumb_metacarpal" child="thumb_proximal"
            location_in_parent="0.0165 -0.0292 -0.0127"
            axis="0.08429500 0.20348799 -0.97544195" coordinate="thumb_mcp_flexion"
            range_min_deg="-40" range_max_deg="45"/>

  <!-- thumb IP at (0.0140, -0.0259, -0.0101) in proximal_thumb [C]; -(Lee ip_flexion axis); Lee
       range -75..25 deg becomes -25..75 deg. -->
  <Body name="thumb_distal" mass="0.003" center_of_mass="0.0056 -0.0104 -0.0044"
        inertia="5e-8 3e-8 5e-8 1e-8 1e-8 -1e-8">
    <Geometry shape="capsule" from="0 0 0" to="0.0081 -0.0150 -0.0058" radius="0.0036" color="0.91 0.87 0.78"/>
  </Body>
  <PinJoint name="thumb_ip" parent="thumb_proximal" child="thumb_distal"
            location_in_parent="0.0140 -0.0259 -0.0101"
            axis="0.05010201 0.47962306 -0.87604310" coordinate="thumb_ip_flexion"
            range_min_deg="-25" range_max_deg="75"/>
  <!-- [E] 18 mm from the IP along the proximal phalanx's direction (the distal mesh is ~18 mm
       long, section 1.3). -->
  <Marker name="thumb_tip" body="thumb_distal" location="0.0081 -0.0150 -0.0058"/>

  <!-- ==== passive thumb joints [E] ==========================================================
       The thumb is passive in the paper's study, moved by its ring and the FDI ulnar head. A
       thumb chain with no joint viscoelasticity swings undamped and puts ~10 Hz ripples into the
       index ring force; real joints are damped. No value for the thumb was found in the
       reference; each thumb coordinate gets a damping c that makes the time constant I/c of the
       segments it carries about 5 ms (I about 4e-5, 5.5e-6 and 3.5e-7 kg m^2 about the CMC, MCP
       and IP), and no stiffness, so the resting pose is not biased. -->
  <CoordinateSpringDamper name="cmc_flexion_passive" coordinate="cmc_flexion" damping="0.005"/>
  <CoordinateSpringDamper name="cmc_abduction_passive" coordinate="cmc_abduction" damping="0.005"/>
  <CoordinateSpringDamper name="thumb_mcp_passive" coordinate="thumb_mcp_flexion" damping="0.001"/>
  <CoordinateSpringDamper name="thumb_ip_passive" coordinate="thumb_ip_flexion" damping="0.0001"/>

  <!-- ==== thumb joint limits [E] ===========================================================
       Without them the thumb's IP joint folds to 127.6 deg in every shipped study (the distal
       phalanx falls under gravity, 0.2 mN m, against 0.1 mN m s/rad of damping only), against its
       declared range of -25..75 deg. No measured end-of-range stiffness of the thumb was found in
       the references; each thumb coordinate gets an OpenSim CoordinateLimitForce whose spring
       starts 5 deg inside each end of the declared range and reaches its full stiffness at the
       end (transition 5 deg), so that no shipped study leaves a declared range: 0.5 N m/rad at
       the CMC (which carries the whole thumb), 0.2 N m/rad at the MCP and IP. No damping beyond
       the spring-dampers above. (OpenSim puts the limits at the range's ends and the transition
       beyond them; here the transition lies inside the range.) -->
  <CoordinateLimitForce name="cmc_flexion_limit" coordinate="cmc_flexion"
                        lower_limit="-0.6981317" upper_limit="0.1745329" transition="0.0872665"
                        lower_stiffness="0.5" upper_stiffness="0.5" damping="0"/>  <!-- -40..10 deg -->
  <CoordinateLimitForce name="cmc_abduction_limit" coordinate="cmc_abduction"
                        lower_limit="-0.3490659" upper_limit="0.3490659" transition="0.0872665"
                        lower_stiffness="0.5" upper_stiffness="0.5" damping="0"/>  <!-- -20..20 deg -->
  <CoordinateLimitForce name="thumb_mcp_flexion_limit" coordinate="thumb_mcp_flexion"
                        lower_limit="-0.6108652" upper_limit="0.6981317" transition="0.0872665"
                        lower_stiffness="0.2" upper_stiffness="0.2" damping="0"/>  <!-- -35..40 deg -->
  <CoordinateLimitForce name="thumb_ip_flexion_limit" coordinate="thumb_ip_flexion"
                        lower_limit="-0.3490659" upper_limit="1.2217305" transition="0.0872665"
                        lower_stiffness="0.2" upper_stiffness="0.2" damping="0"/>  <!-- -20..70 deg -->

  <include file="hand_muscles.xml"/>
</handexo>
