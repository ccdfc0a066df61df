<handexo version="1">
  <include file="../hand_exo.xml"/>
  <Study name="s" accuracy="10" report_interval="1e-300"/>
</handexo>
