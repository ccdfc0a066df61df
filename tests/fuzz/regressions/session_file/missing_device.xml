<handexo version="1">
  <Session name="s" device="missing.csv"/>
</handexo>
