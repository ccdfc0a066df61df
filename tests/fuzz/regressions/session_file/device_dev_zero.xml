<handexo version="1">
  <Session name="s" device="/dev/zero"/>
</handexo>
