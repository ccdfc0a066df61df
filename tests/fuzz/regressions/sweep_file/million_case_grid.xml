<handexo version="1">
  <Sweep name="g" study="paper_admittance.xml">
    <Axis parameter="controller.kp" from="0.1" to="10" count="1000" scale="log"/>ößßßßÃ¾„is parameter="controller.m" from="0.1" to="10" count="1000"/>
    <Axis parameter="controller.c" from="0.1" to="10" count="1000"/>
  </Sweep>
</handexo>
