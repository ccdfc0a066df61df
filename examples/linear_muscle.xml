<?xml version="1.0"?>
<!-- Example (b): the paper's passive study with a seventh muscle, a linear force generator
     (LinearMuscle.cpp) across the MCP on the FDS's line, which load sharing uses like the others.
       handexo --plugin libhandexo_examples.so run examples/linear_muscle.xml --out OUT -->
<handexo version="1">
  <include file="../models/studies/paper_passive.xml"/>
  <LinearMuscle name="linear_flexor" max_isometric_force="20">
    <PathPoint body="hand" location="0.00411 -0.016 -0.00421"/>
    <PathPoint body="proximal_phalanx" location="0.00334 -0.02024 -0.00503"/>
  </LinearMuscle>
</handexo>
