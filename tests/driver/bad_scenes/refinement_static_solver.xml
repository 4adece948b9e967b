<!-- A DE window that grows in a static solve (input/coupled_axial_bridging_scale.xml otherwise):
     only the transient steppers continue on another model: exit 2. -->
<!-- expect: Coupling->Refinement -->
<!-- expect: cannot continue on another model -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Seed Fig. 5, axial: bridging scale coupling of 11 grains and 4 elements"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="11"/>
    <Parameter name="Radius" type="double" value="5.0e-4"/>          <!-- m -->
    <Parameter name="Density" type="double" value="2650.0"/>          <!-- kg/m^3, quartz -->
    <Parameter name="Young's Modulus" type="double" value="2.9e10"/>  <!-- Pa, quartz (seed) -->
    <Parameter name="Poisson's Ratio" type="double" value="0.25"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="5.0e-7"/> <!-- m: delta0 = R/1000 -->
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp left end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Micropolar Continuum">
    <Parameter name="Shear Formulation" type="string" value="Reduced Integration"/>
    <ParameterList name="Material">
      <Parameter name="Elastic Constants" type="string" value="Lame"/>
      <Parameter name="Lambda" type="double" value="1.16e10"/>      <!-- Pa; replaced by the calibration -->
      <Parameter name="Mu" type="double" value="1.16e10"/>
      <Parameter name="Kappa" type="double" value="5.8e9"/>         <!-- kappa/mu = 1/2 (>= 1/3 needed) -->
      <Parameter name="Gamma" type="double" value="2900.0"/>
      <Parameter name="Density" type="double" value="2650.0"/>
      <Parameter name="Micro-Inertia" type="double" value="1.0e-7"/>
    </ParameterList>
    <ParameterList name="Cross Section">
      <Parameter name="Shape" type="string" value="Circular"/>
      <Parameter name="Radius" type="double" value="1.1e-5"/>       <!-- m: the glued contact disc -->
    </ParameterList>
    <ParameterList name="Mesh">
      <Parameter name="Start" type="double" value="3.998e-3"/>      <!-- 4d -->
      <Parameter name="End" type="double" value="1.1994e-2"/>       <!-- 12d -->
      <Parameter name="Number of Elements" type="int" value="4"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Push right end">
        <Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Nodes" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Ramp"/>
          <Parameter name="Value" type="double" value="-1.0e-4"/>    <!-- N: 1e-3 of the glue preload, nearly linear -->
          <Parameter name="Ramp Time" type="double" value="1.0"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Coupling">
    <ParameterList name="Refinement">
      <Parameter name="Criterion" type="string" value="Axial Strain"/>
      <Parameter name="Threshold" type="double" value="1.0e-6"/>
    </ParameterList>
    <Parameter name="Strategy" type="string" value="Bridging Scale"/>
    <Parameter name="Continuum Calibration" type="string" value="Homogenized"/>
    <ParameterList name="Regions">
      <Parameter name="Prescribed Overlap Start" type="double" value="3.998e-3"/>  <!-- a = 4d -->
      <Parameter name="Ghost Overlap Start" type="double" value="5.997e-3"/>       <!-- b = 6d -->
      <Parameter name="Ghost Overlap End" type="double" value="9.995e-3"/>         <!-- c = 10d -->
    </ParameterList>
    <ParameterList name="Energy Partition">
      <Parameter name="Ramp" type="string" value="Linear"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="NOX"/>
    <ParameterList name="Load Stepping">
      <Parameter name="Number of Steps" type="int" value="5"/>
      <Parameter name="Final Time" type="double" value="1.0"/>
    </ParameterList>
    <ParameterList name="Newton">
      <Parameter name="Relative Tolerance" type="double" value="1.0e-10"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
