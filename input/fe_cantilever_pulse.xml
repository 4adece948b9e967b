<!-- Dynamic, micropolar FE only: the cantilever of fe_cantilever_tip_load.xml, consistent mass,
     struck at the tip by a 20 microsecond half-sine force pulse and left to ring, integrated with
     implicit Newmark (average acceleration, which conserves energy for this linear model: the
     total of energy.csv stays constant after the pulse). -->
<!-- check: max_relative_energy_error < 1e-10 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Micropolar cantilever ringing after a tip pulse (FE only, Newmark)"/>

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
      <Parameter name="Shape" type="string" value="Rectangular"/>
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
          <Parameter name="Type" type="string" value="Half Sine Pulse"/>
          <Parameter name="Value" type="double" value="-0.1"/>     <!-- N -->
          <Parameter name="Duration" type="double" value="2.0e-5"/> <!-- s -->
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Newmark"/>
    <ParameterList name="Newmark">
      <Parameter name="Final Time" type="double" value="4.0e-4"/>   <!-- s: about two periods of the first bending mode -->
      <Parameter name="Time Step" type="double" value="2.0e-6"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="5"/>
    <Parameter name="Energy Plot" type="bool" value="true"/>  <!-- energy.png: T, U, W_ext and their balance -->
  </ParameterList>
</ParameterList>
