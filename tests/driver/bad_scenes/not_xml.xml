<!-- expect: cannot read scene -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="unterminated"
