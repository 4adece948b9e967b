<!-- Stability at the extremes (issue 6): stiffness contrast k_n d / EA = 1e-06 between DE and FE.
     11 particles (Linear bonds, k_n = 1e+07 N/m, d = 0.001 m, particle 0 clamped) tied by the
     Interface strategy to a 4-element bar of EA = k_n d / contrast = 1.000000e+10 N (lambda = kappa = 0,
     EA = 2 mu A), length 8 d, end force F = -0.0001 N: springs in series,
     u_tip = F ((n - 1) / k_n + L / EA). -->
<!-- check: nodes.csv id=-1 u = -1.0000008e-10 within 1e-9 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Extreme: DE/FE stiffness contrast 1e-06"/>
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="11"/>
    <Parameter name="Radius" type="double" value="0.0005"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Linear"/>
      <Parameter name="Normal Stiffness" type="double" value="10000000.0"/>
      <Parameter name="Initial Overlap" type="double" value="0.0"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp"><Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/></ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Micropolar Continuum">
    <Parameter name="Shear Formulation" type="string" value="Reduced Integration"/>
    <ParameterList name="Material">
      <Parameter name="Elastic Constants" type="string" value="Lame"/>
      <Parameter name="Lambda" type="double" value="0.0"/>
      <Parameter name="Mu" type="double" value="5000000000000000.0"/>
      <Parameter name="Kappa" type="double" value="0.0"/>
      <Parameter name="Gamma" type="double" value="5000000000.0"/>
    </ParameterList>
    <ParameterList name="Cross Section">
      <Parameter name="Shape" type="string" value="Rectangular"/>
      <Parameter name="Width" type="double" value="1.0e-3"/>
      <Parameter name="Height" type="double" value="1.0e-3"/>
    </ParameterList>
    <ParameterList name="Mesh">
      <Parameter name="Start" type="double" value="0.01"/>
      <Parameter name="End" type="double" value="0.018000000000000002"/>
      <Parameter name="Number of Elements" type="int" value="4"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Push right end"><Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Nodes" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function"><Parameter name="Type" type="string" value="Ramp"/>
          <Parameter name="Value" type="double" value="-0.0001"/>
          <Parameter name="Ramp Time" type="double" value="1.0"/></ParameterList></ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Coupling">
    <Parameter name="Strategy" type="string" value="Interface"/>
    <Parameter name="Continuum Calibration" type="string" value="None"/>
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
