<!-- A glued Hertz-Mindlin chain pulled apart: the glue holds a tension up to the Hertz preload
     F_n(delta0) = 0.115 N; the end force ramps to 0.3 N in 10 load steps, so a bond's overlap
     reaches zero after a few steps and the run must stop, naming the bond and the time, with the
     load steps before it written. -->
<!-- expect: has separated -->
<!-- expect: at t = -->
<ParameterList name="grainbridge">
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="5"/>
    <Parameter name="Radius" type="double" value="5.0e-4"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="5.0e-7"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp"><Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/></ParameterList>
      <ParameterList name="Pull"><Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function"><Parameter name="Type" type="string" value="Ramp"/>
          <Parameter name="Value" type="double" value="0.3"/></ParameterList></ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Piro"><Parameter name="Solver Type" type="string" value="NOX"/>
    <ParameterList name="Load Stepping"><Parameter name="Number of Steps" type="int" value="10"/></ParameterList>
  </ParameterList>
</ParameterList>
