<handexo version="1">
  <include file="/dev/null"/>
</handexo>
