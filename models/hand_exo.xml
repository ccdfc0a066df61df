<?xml version="1.0"?>
<!-- The hand wearing the exoskeleton (paper Fig. 2b): hand.xml and exo.xml, tied together by the
     finger rings. Check it with `handexo validate models/hand_exo.xml --json`.

     RINGS. Each ring is a tri-directional spring-damper (paper eq. 2) between a point on an
     exoskeleton part and its partner on a phalanx, coincident at this initial assembly. Ring frame
     x: along the phalanx (the soft sliding direction), y and z lateral. Positions in the exo part
     frames (see exo.xml for E); they follow from the hand geometry [E]:
       index ring: on the proximal phalanx's joint axis 33 mm distal of the MCP centre (calibrated
         with Lee's wraps, x = 0.05801 in the proximal phalanx frame, so that the motor turns 13.8 deg, slightly under the paper's 14; models/README.md), i.e.
         (0.009323, -0.060229, 0.009276) in the hand frame; x along MCP->PIP.
       thumb ring: midway along the thumb's proximal phalanx, (0.0313, -0.0145, -0.0356) in the
         hand frame; x along thumb MCP->IP.
     Constants: Table 2 for the index ring [C] (kx 500, ky = kz 10000 N/m; cx 80, cy = cz
     200 N s/m). The paper gives none for the thumb ring [E]: lateral as Table 2, but a loose
     slide along the thumb, kx 50 N/m and cx 8 N s/m. Why: with this geometry the thumb part's ring
     moves almost along the thumb's own proximal phalanx, which a straight, passive thumb cannot
     follow (its CMC rotations move the metacarpal head across its axis, not along it); with the
     index ring's kx 500, cx 80 the thumb would load the gear train so that the index ring's
     passive peak force rose from 1.44 N to 2.71 N (1.18 N with no thumb ring at all; measured
     with `handexo run models/studies/paper_passive.xml --set thumb_ring.stiffness=...`). -->
<handexo version="1">
  <include file="hand.xml"/>
  <include file="exo.xml"/>

  <RingBushing name="index_ring" ring_body="index_part" finger_body="proximal_phalanx"
               ring_location="0.05801 0.01006 -0.00598" ring_orientation_deg="0 -10.0 10.14"
               stiffness="500 10000 10000" damping="80 200 200"/>
  <RingBushing name="thumb_ring" ring_body="thumb_part" finger_body="thumb_proximal"
               ring_location="0.012303 0.032033 -0.038862" ring_orientation_deg="0 21.3 26.72"
               stiffness="50 10000 10000" damping="8 200 200"/>

  <!-- The tri-axial load cell on the index ring: its z axis is perpendicular to the phalanx in the
       plane of flexion, pointing palmar, so a finger pushing the ring into flexion reads +z (the
       paper's "Z force"). Sensor frame = ring frame turned 180 deg about its x. 155 Hz [C]. -->
  <LoadCell name="load_cell" bushing="index_ring" orientation_deg="180 0 0" sample_rate="155"/>
</handexo>
