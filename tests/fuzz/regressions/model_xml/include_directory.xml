<handexo version="1">
  <include file="."/>
</handexo>
