<!-- expect: Coupling -->
<!-- expect: no "Coupling" sublist -->
<ParameterList name="grainbridge">
  <ParameterList name="Discrete Elements"><Parameter name="Number of Particles" type="int" value="5"/></ParameterList>
  <ParameterList name="Micropolar Continuum"><ParameterList name="Mesh"/></ParameterList>
  <ParameterList name="Piro"><Parameter name="Solver Type" type="string" value="NOX"/></ParameterList>
</ParameterList>
