<handexo version="1">
  <include file="fuzz.xml"/>
</handexo>
