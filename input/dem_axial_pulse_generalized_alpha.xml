<!-- Dynamic: the pulse of dem_axial_pulse.xml integrated implicitly by the generalized-alpha
     method (Chung & Hulbert 1993) with spectral radius rho_inf = 0.8, at dt = 1e-6 s (0.73 of the
     explicit critical step): second order, unconditionally stable, damping only the highest
     frequencies. -->
<!-- The pulse (20 us) spans 20 steps and excites mostly omega dt < 0.5, where the method's
     dissipation is below 1e-3 per period: T + U - W_ext stays within 3.0e-3 (measured) of E_0. -->
<!-- check: max_relative_energy_error < 1e-2 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Axial pulse through an 11-particle quartz chain, generalized-alpha"/>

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
      <ParameterList name="Strike right end">
        <Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Half Sine Pulse"/>
          <Parameter name="Value" type="double" value="-0.05"/>      <!-- N -->
          <Parameter name="Duration" type="double" value="2.0e-5"/>  <!-- s -->
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Generalized Alpha"/>
    <ParameterList name="Generalized Alpha">
      <Parameter name="Final Time" type="double" value="2.0e-4"/>
      <Parameter name="Time Step" type="double" value="1.0e-6"/>
      <Parameter name="Spectral Radius" type="double" value="0.8"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="10"/>
    <Parameter name="Energy Plot" type="bool" value="true"/>  <!-- energy.png: T, U, W_ext and their balance -->
  </ParameterList>
</ParameterList>
