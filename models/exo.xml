<?xml version="1.0"?>
<!-- The 1-DOF hand exoskeleton of Zhou, Mont, Adamovich (paper section 2.1, Table 1): a base on the
     back of the hand with a servo (Dynamixel XM430-W350) driving the top gear, which turns the gear
     of the index part, which turns the gear of the thumb part: three equal gears, one degree of
     freedom. Included by hand_exo.xml, which adds the finger rings; it names the body `hand` of
     hand.xml, so it is not a model on its own.
     Tags: [C] from the paper or shared/reference/model-parameters.md, [E] estimate.

     FRAMES. Every exoskeleton body frame E has Table 1's axes: x fore-aft (distal, along the
     finger), y vertical (the gear axes, along gravity when worn as in the paper), z lateral. In the
     hand frame H of hand.xml (x radial, y proximal, z dorsal): x_E = -y_H, y_E = +x_H, z_E = +z_H,
     i.e. E is H turned -90 deg about z_H. The gear axes are E's y, parallel to the index MCP
     flexion axis within 4 deg; gravity (-x_H = -y_E) acts along them, as in the paper.

     GEOMETRY [E]. The paper gives no dimensions. The index gear axis sits 24 mm proximal of the
     index MCP centre and 16 mm dorsal of the proximal phalanx's axis (over the second metacarpal,
     on the back of the hand), chosen from the 2D kinematics of a ring tied to the finger: of the
     axis positions at least 16 mm dorsal, it is one that turns the index part by 13-14 deg for
     25 deg of MCP flexion (the paper's Fig. 7) with the least sliding of the finger in its ring
     (2.5 mm); a position 10 mm proximal and 20 mm dorsal gave the same angle with 4.2 mm of
     sliding and a 2.4 N passive ring force. Gear pitch radius 6 mm: the motor gear is 12 mm
     proximal of the index gear, the thumb gear 12 mm palmar of it. The base frame's origin is
     midway between the motor and index gears. The ring positions and the motor's damping are
     the calibration parameters of the study (models/README.md). -->
<handexo version="1">
  <!-- Base, Table 1 [C]: 0.122 kg; MOI 6.62e-1, 8.39e-1, 6.94e-1 kg cm^2 about its centre of
       mass [C], taken at the base origin [E]. Welded to the back of the hand. -->
  <Body name="exo_base" mass="0.122" inertia="6.62e-5 8.39e-5 6.94e-5 0 0 0">
    <!-- [E] drawn: the plate behind the gears (ulnar side) and the servo (XM430, 46.5 x 34 x
         28.5 mm) over the back of the hand. The gears, rings and load cell are drawn by their
         components (pitch-radius cylinders on the pin axes, tori, a small box). -->
    <Geometry shape="box" location="0 -0.0040 -0.0040" size="0.0320 0.0030 0.0300" color="0.26 0.28 0.31"/>
    <Geometry shape="box" location="-0.0080 -0.0225 0.0080" size="0.0465 0.0340 0.0285" color="0.10 0.10 0.11"/>
  </Body>
  <WeldJoint name="exo_mount" parent="hand" child="exo_base"
             location_in_parent="-0.000733 0.003803 0.015262" orientation_in_parent_deg="0 0 -90"/>

  <!-- Motor (top) gear with the servo horn [E]: 5 g disc of 6 mm radius. The servo's rotor
       inertia reflected through its 353.5:1 gearbox is not modelled (the paper's passive mode
       shows only a small damping). -->
  <Body name="motor_gear" mass="0.005" inertia="4.5e-8 9e-8 4.5e-8 0 0 0">
    <Geometry shape="cylinder" from="0 0.0005 0" to="0 -0.0045 0" radius="0.0025" color="0.10 0.10 0.11"/>
  </Body>
  <PinJoint name="motor_gear_pin" parent="exo_base" child="motor_gear" axis="0 -1 0"
            location_in_parent="-0.006 0 0" coordinate="motor_angle"
            range_min_deg="-90" range_max_deg="90"/>

  <!-- Index part with its gear and ring, Table 1 [C]: 29.5 g; MOI 6.11e-2, 5.56e-1, 5.58e-1
       kg cm^2. Frame origin on the gear axis; centre of mass midway to the ring [E]. -->
  <Body name="index_part" mass="0.0295" center_of_mass="0.0290 0.0050 -0.0030"
        inertia="6.11e-6 5.56e-5 5.58e-5 0 0 0">
    <!-- [E] drawn: the arm from the gear to the load cell over the ring -->
    <Geometry shape="capsule" from="0.0030 0.0020 0" to="0.0560 0.0100 0.0095" radius="0.0025" color="0.26 0.28 0.31"/>
  </Body>
  <PinJoint name="index_gear_pin" parent="exo_base" child="index_part" axis="0 -1 0"
            location_in_parent="0.006 0 0" coordinate="index_gear_angle"
            range_min_deg="-90" range_max_deg="90"/>

  <!-- Thumb part with its gear and ring, Table 1 [C]: 6.4 g; MOI 9.2e-3, 6.51e-2, 6.43e-2
       kg cm^2. Centre of mass midway to the thumb ring [E]. -->
  <Body name="thumb_part" mass="0.0064" center_of_mass="0.0062 0.0160 -0.0194"
        inertia="9.2e-7 6.51e-6 6.43e-6 0 0 0">
    <Geometry shape="capsule" from="0 0.0020 0" to="0.0106 0.0276 -0.0335" radius="0.0020" color="0.26 0.28 0.31"/>
  </Body>
  <PinJoint name="thumb_gear_pin" parent="exo_base" child="thumb_part" axis="0 -1 0"
            location_in_parent="0.006 0 -0.012" coordinate="thumb_gear_angle"
            range_min_deg="-90" range_max_deg="90"/>

  <!-- Three equal gears [C]: motor +t turns the index gear -t and that the thumb gear +t. All
       three pins turn about -y_E (down), so that the motor angle is positive while the finger
       flexes (the index part then turns by a negative angle about -y_E, i.e. palmar), as the
       paper's Fig. 7 plots it. Each mesh is the equation q_driven = ratio q_driver.
       form="reduced" makes the train one mobility: the index and thumb parts are geared
       followers of the motor gear (no constraint, no mobilities of their own), their moments of
       inertia about their axes are added to the motor gear's, and their weights act through the
       gears. It is exact here, as the base is welded to the hand and the hand to ground, and it
       moves as the two-constraint forms do (tests/devices/GearTrainTest.cpp,
       tests/studies/HybridStudyTest.cpp) at half the cost per realization: the passive study
       runs in 0.19 s instead of 0.35 s. form="linear" (a direct Constraint::Custom per mesh) or
       "coupler" (Simbody's CoordinateCoupler) keep the three parts as Simbody bodies, for a
       base that moves. -->
  <GearTrain name="gears" device="exoskeleton" form="reduced">
    <Mesh driver="motor_angle" driven="index_gear_angle" ratio="-1"/>
    <Mesh driver="index_gear_angle" driven="thumb_gear_angle" ratio="-1"/>
  </GearTrain>

  <!-- The servo: stall torque 4.1 N m at 12 V [C, XM430-W350]. Its damping when back-driven
       is calibrated (with Lee's wraps) so that the passive run's peak ring force is 1.4386 N, slightly under the
       paper's 1.45 N (models/README.md); no Coulomb friction. -->
  <Motor name="motor" coordinate="motor_angle" torque_limit="4.1" damping="0.1066"
         coulomb_friction="0"/>
</handexo>
