<?xml version="1.0"?>
<!-- A small sweep that scripts/check-mpi runs twice, with mpirun -np 2 and with two threads, to
     check that both give one summary: one State parameter (kp), one rebuild (sample_rate). -->
<handexo version="1">
  <Sweep name="mpi_check" study="paper_admittance.xml">
    <Set parameter="study.duration" value="0.2"/>
    <Case name="sampled" set="controller.sample_rate=155"/>
    <Case name="heavy" set="controller.m=1"/>
    <Axis parameter="controller.kp" values="0.5 1 2 4"/>
  </Sweep>
</handexo>
