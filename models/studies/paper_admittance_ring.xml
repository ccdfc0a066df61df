<?xml version="1.0"?>
<!-- paper_admittance.xml with the virtual mass on the ring's path (RingAdmittanceController):
     the paper (section 2.2) has a virtual end-effector mass in task space but does not say
     whether it moves freely in 3D (paper_admittance.xml) or along the circle the ring centre
     moves on, driven by the ring force's tangential component, as here. Everything else, and the
     component's name "controller", as in paper_admittance.xml: m = 0.01 kg, kp = 1, kd = 0,
     c = 0.01; the index MCP closes 0 -> 25 deg and opens back to 0 over 1.5 s. Run it with
       handexo run models/studies/paper_admittance_ring.xml --out results/admittance_ring -->
<handexo version="1">
  <include file="../hand_exo.xml"/>

  <!-- CPodes (implicit BDF) at 1e-3 matches an RK-Merson run at 1e-8 to 0.02% in peak ring
       force, with a tenth of the realizations (models/README.md) -->
  <Study name="study" duration="1.5" report_interval="0.001" integrator="cpodes"
         accuracy="1e-3" motion_coordinate="mcp_flexion"/>

  <!-- the ID joints: a raised cosine (smooth, symmetric) for the MCP, the others held -->
  <PrescribedCoordinate name="mcp_motion" coordinate="mcp_flexion" shape="raised_cosine"
                        amplitude_deg="25" period="1.5" cycles="1"/>
  <PrescribedCoordinate name="abduction_hold" coordinate="mcp_abduction" shape="constant" offset="0"/>
  <PrescribedCoordinate name="pip_hold" coordinate="pip_flexion" shape="constant" offset="0"/>
  <PrescribedCoordinate name="dip_hold" coordinate="dip_flexion" shape="constant" offset="0"/>

  <!-- virtual mass on the ring centre's circle, at rest at the motor angle, driven by the load
       cell's force along the circle's tangent; its angle is the desired one; eq. 1 -->
  <RingAdmittanceController name="controller" motor="motor" load_cell="load_cell"
                            ring_gear="index_gear_angle" gear_ratio="-1" m="0.01" c="0.01"
                            kp="1" kd="0"/>

  <!-- paper eq. 3: p = 2, w = 100, over the index joints (the thumb is forward dynamics; the
       FDI ulnar head, which pulls on it, applies its solved force: tension_feedback) -->
  <LoadSharing name="load_sharing" solver="auto" p="2" w="100"
               coordinates="mcp_flexion mcp_abduction pip_flexion dip_flexion"/>
</handexo>
