<handexo version="1">
  <include file="/dev/zero"/>
</handexo>
