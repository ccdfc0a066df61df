<?xml version="1.0"?>
<!-- Example (d): a device component of one's own (RingForceGauge.cpp), a second force gauge on
     the thumb ring, recorded with the ring's own force by a Report.
       handexo --plugin libhandexo_examples.so run examples/ring_force_gauge.xml --out OUT -->
<handexo version="1">
  <include file="../models/studies/paper_passive.xml"/>
  <RingForceGauge name="thumb_gauge" bushing="thumb_ring" gain="1.02" bias="0 0 0.05"/>
  <Report name="report" interval="0.001" outputs="thumb_ring.force thumb_gauge.reading thumb_gauge.magnitude"/>
</handexo>
