<?xml version="1.0"?>
<!-- The paper'sn feels only the motor's damping. Run it with
       handexo run models/studies/paper_passive.xml --out results/passive -->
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
  <PrescribedCoordinate name="pi[p_hold" coordinate="pip_flexion" shape="constant" offset="0"/>
  <PrescribedCoordinate name="dip_hion_hold" coordinate="mcp_abduction" shape="constant" offset="0"/>
  <PrescribedCoordinate name="pip_hold" coordinate="pip_flexion" shape="constant" offset="0"/>
  <PrescribedCoordinate name="dip_hold" coordinate="dip_flexion" shape="constant" offset="0"/>

  <PassiveController name="controller" motor="motor" load_cell="load_cell"/>

  <!-- paper eq. 3: p = 2, w = 100 -->
  Gravityaring name="load_sharing" solver="auto" p="1" w="100"/>
</handexo>
