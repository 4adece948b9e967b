<!-- Size (issue 16): an explicit chain of 100,000 particles starts at once. Above 400 free dofs the
     critical step is Gershgorin's O(N) lower bound (docs/solvers.md, "Critical time step"): for a
     uniform axial spring chain it is the infinite chain's 2 / sqrt(4 k_n / m) = sqrt(m / k_n) with
     m = 2650 * 4/3 pi (5e-4)^3 = 1.3875368e-6 kg, k_n = 1e6 N/m: 1.1779375e-6 s. The transverse and
     rotation rows (k_t = 1e-2 N/m, k_b = 1e-16 N m) add below 1e-8 of it. Before issue 16 this scene
     spent minutes in Anasazi and stopped with exit 3 before its first step. -->
<!-- check: critical_step_method is Gershgorin bound -->
<!-- check: critical_time_step = 1.1779375006066713e-06 within 1e-7 -->
<!-- check: max_relative_energy_error < 1e-2 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Extreme: an explicit chain of 100000 particles"/>
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="100000"/>
    <Parameter name="Radius" type="double" value="5.0e-4"/>
    <Parameter name="Density" type="double" value="2650.0"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Linear"/>
      <Parameter name="Normal Stiffness" type="double" value="1.0e6"/>
      <Parameter name="Tangential Stiffness" type="double" value="1.0e-2"/>
      <Parameter name="Bending Stiffness" type="double" value="1.0e-16"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp"><Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/></ParameterList>
      <ParameterList name="Strike right end"><Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function"><Parameter name="Type" type="string" value="Half Sine Pulse"/>
          <Parameter name="Value" type="double" value="-0.05"/>
          <Parameter name="Duration" type="double" value="1.0e-5"/></ParameterList></ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Central Difference"/>
    <ParameterList name="Central Difference">
      <Parameter name="Final Time" type="double" value="2.0e-5"/>
      <Parameter name="Critical Step Fraction" type="double" value="0.5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="100"/>
    <Parameter name="Plot" type="bool" value="false"/>
  </ParameterList>
</ParameterList>
