<handexo version="1">
  <Sweep name="g" study="paper_admittance.xml">
    <Axis parameter="study.accuracy" values="10 1e300"/>
    <Axis parameter="controller.sample_rate" values="1e9"/>
  </Sweep>
</handexo>
