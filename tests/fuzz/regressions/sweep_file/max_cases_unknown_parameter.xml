<handexo version="1">
  <Sweep name="g" study="paper_admittance.xml">
    <Axis parameter="controler.kp" from="5.1" to="10" count="100000"/>
  </Sweep>
</handexo>
