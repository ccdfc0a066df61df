<?xml version="1.0"?>
<!-- An admittance case of the paper (section 3.2): m = 0.01 kg, kp = 1, kd = 0, c = 0.01: the index MCP closes 0 -> 25 deg and opens back to 0
     over 1.5 s (Fig. 7), PIP, DIP and MCP abduction held at 0;
     the motor follows the admittance law. Run it with
       handexo run models/studies/paper_admittance.xml --out results/admittance -->
<handexo version="1">
  <include file="../hand_exo.xml"/>

  <!-- CPodes (implicit BDF) at 1e-3 matches an RK-Merson run at 1e-8 to 0.02% in peak ring
       force, with a tenth of the realizations (models/README.md) -->
  <Study name="study" duration="1.5" report_interval="0.001" integrator="cpodes"
         accuracy="1e-3"/>

  <!-- the ID joints: a raised cosine (smooth, symmetric) for the MCP, the others held -->
  <PrescribedCoordinate name="mcp_motion" coordinate="mcp_flexion" shape="raised_cosine"
                        amplitude_deg="25" period="1.5" cycles="1"/>
  <PrescribedCoordinate name="abduction_hold" coordinate="mcp_abduction" shape="constant" offset="0"/>
  <PrescribedCoordinate name="pip_hold" coordinate="pip_flexion" shape="constant" offset="0"/>
  <PrescribedCoordinate name="dip_hold" coordinate="dip_flexion" shape="constant" offset="0"/>

  <!-- virtual mass at the ring centre, driven by the load cell; IK to the motor angle; eq. 1 -->
  <AdmittanceController name="controller" motor="motor" load_cell="load_cell" m="0.01" c="0.01"
                        kp="1" kd="0"/>

  <!-- paper eq. 3: p = 2, w = 100 -->
  <LoadSharing name="load_sharing" solver="auto" p="2" w="100"/>
</handexo>
