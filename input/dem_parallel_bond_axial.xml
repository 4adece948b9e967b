<!-- Static axial pull on a chain of 5 cemented particles: Parallel Bond (the elastic part of
     Potyondy & Cundall's 2004 bonded-particle model). Each bond is a cement cylinder of radius
     lambda R = 0.5 mm between centres L = 2 R = 2 mm apart, modulus E = 1e7 Pa:
     k_n = E pi (lambda R)^2 / L = 3926.99 N/m. Four bonds in series under F = 1e-3 N:
     u_tip = 4 F / k_n = 1.0185916e-6 m. -->
<!-- check: particles.csv id=-1 qx = 1.01859163578813e-06 within 1e-10 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Static axial pull on a 5-particle parallel-bonded chain"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="5"/>
    <Parameter name="Radius" type="double" value="1.0e-3"/>
    <Parameter name="Young's Modulus" type="double" value="1.0e7"/>  <!-- Pa: the cement's modulus -->
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Parallel Bond"/>
      <Parameter name="Initial Overlap" type="double" value="0.0"/>
      <Parameter name="Bond Radius Multiplier" type="double" value="0.5"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp left end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/>
      </ParameterList>
      <ParameterList name="Pull right end">
        <Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Ramp"/>
          <Parameter name="Value" type="double" value="1.0e-3"/>  <!-- N -->
          <Parameter name="Ramp Time" type="double" value="1.0"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="NOX"/>
    <ParameterList name="Load Stepping">
      <Parameter name="Number of Steps" type="int" value="1"/>
      <Parameter name="Final Time" type="double" value="1.0"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Plot" type="bool" value="false"/>
  </ParameterList>
</ParameterList>
