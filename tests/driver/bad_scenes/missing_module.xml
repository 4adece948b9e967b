<!-- expect: no module -->
<ParameterList name="grainbridge">
  <ParameterList name="Piro"><Parameter name="Solver Type" type="string" value="NOX"/></ParameterList>
</ParameterList>
