<!-- expect: Mu -->
<!-- expect: out of range -->
<ParameterList name="grainbridge">
  <ParameterList name="Micropolar Continuum">
    <ParameterList name="Material">
      <Parameter name="Elastic Constants" type="string" value="Lame"/>
      <Parameter name="Lambda" type="double" value="1.16e10"/>
      <Parameter name="Mu" type="double" value="-1.16e10"/>
    </ParameterList>
    <ParameterList name="Cross Section">
      <Parameter name="Shape" type="string" value="Circular"/>
      <Parameter name="Radius" type="double" value="5e-4"/>
    </ParameterList>
    <ParameterList name="Mesh">
      <Parameter name="Start" type="double" value="0.0"/>
      <Parameter name="End" type="double" value="1e-2"/>
      <Parameter name="Number of Elements" type="int" value="4"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Piro"><Parameter name="Solver Type" type="string" value="NOX"/></ParameterList>
</ParameterList>
