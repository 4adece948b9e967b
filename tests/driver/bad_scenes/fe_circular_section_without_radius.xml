<!-- expect: Cross Section->Radius" = 0 is out of range -->
<!-- expect: a Circular cross-section needs it -->
<!-- Shape Circular, but only Width and Height are given. -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Micropolar cantilever under a tip force (FE only)"/>

  <ParameterList name="Micropolar Continuum">
    <Parameter name="Shear Formulation" type="string" value="Interdependent"/>
    <Parameter name="Mass" type="string" value="Consistent"/>
    <ParameterList name="Material">
      <Parameter name="Elastic Constants" type="string" value="Lame"/>
      <Parameter name="Lambda" type="double" value="1.16e10"/>      <!-- Pa: quartz, E = 2.9e10, nu = 0.25 -->
      <Parameter name="Mu" type="double" value="1.16e10"/>          <!-- Pa -->
      <Parameter name="Kappa" type="double" value="1.16e9"/>        <!-- Pa: 0.1 mu -->
      <Parameter name="Gamma" type="double" value="2900.0"/>        <!-- N: mu R^2, R = 5e-4 m -->
      <Parameter name="Density" type="double" value="2650.0"/>      <!-- kg/m^3 -->
      <Parameter name="Micro-Inertia" type="double" value="1.0e-7"/> <!-- m^2: 2/5 R^2 -->
    </ParameterList>
    <ParameterList name="Cross Section">
      <Parameter name="Shape" type="string" value="Circular"/>
      <Parameter name="Width" type="double" value="1.0e-3"/>        <!-- m, along x3 -->
      <Parameter name="Height" type="double" value="1.0e-3"/>       <!-- m, along x2 (bending) -->
    </ParameterList>
    <ParameterList name="Mesh">
      <Parameter name="Start" type="double" value="0.0"/>
      <Parameter name="End" type="double" value="1.0e-2"/>          <!-- m -->
      <Parameter name="Number of Elements" type="int" value="10"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp left end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Nodes" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/>
      </ParameterList>
      <ParameterList name="Tip force">
        <Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Nodes" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{y}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Ramp"/>
          <Parameter name="Value" type="double" value="-0.1"/>     <!-- N -->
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
    <ParameterList name="Newton">
      <Parameter name="Relative Tolerance" type="double" value="1.0e-12"/>
      <Parameter name="Print Iterations" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
