<!-- A transient scene that leaves "Final Time" to the solver's default (1e-3 s for the transient
     solvers, docs/input-reference.md): Newmark at a 1e-4 s step must run 10 steps, with and
     without the quiet option (check_defaults_untouched.py). The progress line once inserted its own
     default of 1.0 s into the scene before the solver read it (10,000 steps unless quiet). -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Newmark without Final Time: the solver's default"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="5"/>
    <Parameter name="Radius" type="double" value="5.0e-4"/>
    <Parameter name="Density" type="double" value="2650.0"/>
    <Parameter name="Young's Modulus" type="double" value="2.9e10"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.25"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="5.0e-7"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp left end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/>
      </ParameterList>
      <ParameterList name="Strike right end">
        <Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Half Sine Pulse"/>
          <Parameter name="Value" type="double" value="-1.0e-3"/>    <!-- N -->
          <Parameter name="Duration" type="double" value="2.0e-4"/>  <!-- s -->
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Newmark"/>
    <ParameterList name="Newmark">
      <Parameter name="Time Step" type="double" value="1.0e-4"/>    <!-- no Final Time: the default -->
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Plot" type="bool" value="false"/>
  </ParameterList>
</ParameterList>
