<!-- Stability at the extremes (issue 6): central differences on an Interface-coupled chain and bar (consistent FE mass) at
     0.99 of the critical step the driver computes from the COUPLED mass and stiffness: 20000 steps must stay
     bounded (finite outputs, energy balance within the O(1) oscillation bound 1/(1 - 0.99^2) of central differences). -->
<!-- check: max_relative_energy_error < 50 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Extreme: 0.99 of the coupled critical step"/>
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
    <Parameter name="Mass" type="string" value="Consistent"/>
    <Parameter name="Shear Formulation" type="string" value="Reduced Integration"/>
    <ParameterList name="Material">
      <Parameter name="Elastic Constants" type="string" value="Lame"/>
      <Parameter name="Lambda" type="double" value="0.0"/>
      <Parameter name="Mu" type="double" value="5000000000.0"/>
      <Parameter name="Kappa" type="double" value="0.0"/>
      <Parameter name="Gamma" type="double" value="5000.0"/>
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
        <Parameter name="Components" type="Array(string)" value="{x, y}"/>
        <ParameterList name="Function"><Parameter name="Type" type="string" value="Constant"/>
          <Parameter name="Value" type="double" value="-0.0001"/></ParameterList></ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Coupling">
    <Parameter name="Strategy" type="string" value="Interface"/>
    <Parameter name="Continuum Calibration" type="string" value="None"/>
  </ParameterList>
  <ParameterList name="Piro"><Parameter name="Solver Type" type="string" value="Central Difference"/>
    <ParameterList name="Central Difference">
      <Parameter name="Critical Step Fraction" type="double" value="0.99"/>
      <Parameter name="Final Time" type="double" value="0.005"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output"><Parameter name="Plot" type="bool" value="false"/></ParameterList>
</ParameterList>
