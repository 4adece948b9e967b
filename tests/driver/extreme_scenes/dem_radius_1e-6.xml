<!-- Stability at the extremes (issue 6): particle radius R = 1e-06 m (unit scaling): glued Hertz-Mindlin chain of 5
     quartz grains, R = 1e-06 m, delta0 = R/1000, clamped at particle 0, the last pushed by F = 0.1 F_n(delta0) = 4.611269e-08 N
     (1 load step(s)). Every bond carries F: F_n(delta) = F_n(delta0) + F, F_n = 4/3 E* sqrt(R*) delta^(3/2),
     E* = E/(2(1-nu^2)), R* = R/2, so delta = delta0 (1 + 0.1)^(2/3) and u_tip = -(n-1) (delta - delta0). -->
<!-- check: particles.csv id=-1 qx = -2.6240894706644263e-10 within 1e-9 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Extreme: radius 1e-06 m"/>
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="5"/>
    <Parameter name="Radius" type="double" value="1e-06"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="9.999999999999999e-10"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp"><Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/></ParameterList>
      <ParameterList name="Push"><Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function"><Parameter name="Type" type="string" value="Ramp"/>
          <Parameter name="Value" type="double" value="-4.611269073599566e-08"/>
          <Parameter name="Ramp Time" type="double" value="1.0"/></ParameterList></ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="NOX"/>
    <ParameterList name="Load Stepping">
      <Parameter name="Number of Steps" type="int" value="1"/>
      <Parameter name="Final Time" type="double" value="1.0"/>
    </ParameterList>
    <ParameterList name="Newton">
      <Parameter name="Relative Tolerance" type="double" value="1e-12"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output"><Parameter name="Plot" type="bool" value="false"/></ParameterList>
</ParameterList>
