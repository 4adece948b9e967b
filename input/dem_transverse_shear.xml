<!-- Static transverse shear of an 11-particle glued quartz chain: both ends clamped against
     rotation, the right end moved sideways by 0.1 micrometre in 4 load steps. -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Static transverse shear of an 11-particle quartz chain"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="11"/>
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
      <ParameterList name="Hold right end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x, rotation}"/>
      </ParameterList>
      <ParameterList name="Shear right end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{y}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Ramp"/>
          <Parameter name="Value" type="double" value="1.0e-7"/>      <!-- m -->
          <Parameter name="Ramp Time" type="double" value="1.0"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="NOX"/>
    <ParameterList name="Load Stepping">
      <Parameter name="Number of Steps" type="int" value="4"/>
    </ParameterList>
    <!-- Converge to round-off: the axial displacements are a second-order effect of the shear
         (the Mindlin stiffness grows with the overlap), 1e-4 of the transverse ones. -->
    <ParameterList name="Newton">
      <Parameter name="Relative Tolerance" type="double" value="1.0e-14"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
