<?xml version="1.0"?>
<!-- Example (a): the paper's passive motion with a control law of one's own
     (ImpedanceController.cpp) that follows the MCP angle, read as the output mcp_flexion.value.
       handexo --plugin libhandexo_examples.so run examples/impedance_controller.xml --out OUT -->
<handexo version="1">
  <include file="../models/hand_exo.xml"/>
  <Study name="study" duration="1.5" report_interval="0.001" integrator="cpodes"
         accuracy="1e-3" motion_coordinate="mcp_flexion"/>
  <PrescribedCoordinate name="mcp_motion" coordinate="mcp_flexion" shape="raised_cosine"
                        amplitude_deg="25" period="1.5" cycles="1"/>
  <PrescribedCoordinate name="abduction_hold" coordinate="mcp_abduction" shape="constant" offset="0"/>
  <PrescribedCoordinate name="pip_hold" coordinate="pip_flexion" shape="constant" offset="0"/>
  <PrescribedCoordinate name="dip_hold" coordinate="dip_flexion" shape="constant" offset="0"/>
  <ImpedanceController name="controller" motor="motor" load_cell="load_cell"
                       ring_gear="index_gear_angle" gear_ratio="-1"
                       finger_coordinate="mcp_flexion" k="0.05" b="0.002"/>
  <LoadSharing name="load_sharing" solver="auto" p="2" w="100"
               coordinates="mcp_flexion mcp_abduction pip_flexion dip_flexion"/>
  <Report name="report" interval="0.001"
          outputs="mcp_flexion.value motor.angle motor.speed controller.torque controller.desired_angle"/>
</handexo>
