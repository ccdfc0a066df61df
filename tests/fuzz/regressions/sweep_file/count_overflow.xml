<handexo version="1">
  <Sweep name="g" study="paper_admittance.xml">
    <Axis parameter="controller.kp" from="0.1" to="10" count="1e300"/>
  </Sweep>
</handexo>
