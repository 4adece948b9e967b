<!-- Stability at the extremes (issue 6): a load given as a Table function (piecewise linear, up to 2 F and back to F = 0.001 N) on a
     two-particle chain (one Linear bond, k_n = 1e+07 N/m) in 4 load steps: u_1 = F / k_n at the end. -->
<!-- check: particles.csv id=1 qx = 1e-10 within 1e-12 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Extreme: a Table load"/>
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="2"/>
    <Parameter name="Radius" type="double" value="0.001"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Linear"/>
      <Parameter name="Normal Stiffness" type="double" value="10000000.0"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp"><Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/></ParameterList>
      <ParameterList name="Push"><Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function"><Parameter name="Type" type="string" value="Table"/>
          <Parameter name="Times" type="Array(double)" value="{0.0, 0.5, 1.0}"/>
          <Parameter name="Values" type="Array(double)" value="{0.0, 0.002, 0.001}"/></ParameterList></ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="NOX"/>
    <ParameterList name="Load Stepping">
      <Parameter name="Number of Steps" type="int" value="4"/>
      <Parameter name="Final Time" type="double" value="1.0"/>
    </ParameterList>
    <ParameterList name="Newton">
      <Parameter name="Relative Tolerance" type="double" value="1e-12"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output"><Parameter name="Plot" type="bool" value="false"/></ParameterList>
</ParameterList>
