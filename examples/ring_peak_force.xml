<?xml version="1.0"?>
<!-- Example (c): the paper's passive study with an analysis of one's own (RingPeakForce.cpp):
     the thumb ring's force magnitude every frame and its peak in summary.json.
       handexo --plugin libhandexo_examples.so run examples/ring_peak_force.xml --out OUT -->
<handexo version="1">
  <include file="../models/studies/paper_passive.xml"/>
  <RingPeakForce name="thumb_peak" ring="thumb_ring"/>
</handexo>
