<?xml version="1.0"?>
<!-- Beyond the paper: where the admittance controller oscillates, over kp x m on a log grid
     (13 x 13), with the controller continuous; c = 0.01, kd = 0 as in the paper.
     `handexo paper --stability-map --out DIR` runs it with its companions and draws the map;
     as a plain sweep:  handexo sweep models/studies/stability_map.xml --out DIR -->
<handexo version="1">
  <Sweep name="stability_map" study="paper_admittance.xml">
    <Axis parameter="controller.kp" from="0.1" to="10" count="13" scale="log"/>
    <Axis parameter="controller.m" from="0.0003" to="10" count="13" scale="log"/>
  </Sweep>
</handexo>
