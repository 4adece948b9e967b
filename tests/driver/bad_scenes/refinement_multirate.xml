<!-- A DE window that grows under the multi-time-step stepper (input/coupled_axial_pulse_multirate.xml
     otherwise), which would start its interface multipliers and dissipation anew at a change: exit 2. -->
<!-- expect: Coupling->Refinement -->
<!-- expect: cannot continue on a changed model -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Axial pulse through the Arlequin overlap, particles at dt, continuum at 10 dt (multi-time-step central differences)"/>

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
    <Parameter name="Mass" type="string" value="Lumped"/>
    <ParameterList name="Material">
      <Parameter name="Elastic Constants" type="string" value="Lame"/>
      <Parameter name="Lambda" type="double" value="3.1e11"/>       <!-- Pa -->
      <Parameter name="Mu" type="double" value="3.0e11"/>
      <Parameter name="Kappa" type="double" value="1.5e11"/>        <!-- kappa/mu = 1/2 -->
      <Parameter name="Gamma" type="double" value="2900.0"/>
      <Parameter name="Density" type="double" value="3.66e6"/>      <!-- kg/m^3: rho A = the chain's m/d -->
      <Parameter name="Micro-Inertia" type="double" value="1.0e-3"/> <!-- m^2: lowers the shear-rotation cutoff -->
    </ParameterList>
    <ParameterList name="Cross Section">
      <Parameter name="Shape" type="string" value="Circular"/>
      <Parameter name="Radius" type="double" value="1.1e-5"/>       <!-- m: the glued contact disc -->
    </ParameterList>
    <ParameterList name="Mesh">
      <Parameter name="Start" type="double" value="3.998e-3"/>      <!-- 4d -->
      <Parameter name="End" type="double" value="4.3978e-2"/>       <!-- 44d: elements of 10d -->
      <Parameter name="Number of Elements" type="int" value="4"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Push right end">
        <Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Nodes" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Half Sine Pulse"/>
          <Parameter name="Value" type="double" value="-1.0e-4"/>    <!-- N: 1e-3 of the glue preload, nearly linear -->
          <Parameter name="Duration" type="double" value="2.0e-5"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Coupling">
    <ParameterList name="Refinement">
      <Parameter name="Criterion" type="string" value="Axial Strain"/>
      <Parameter name="Threshold" type="double" value="1.0e-6"/>
    </ParameterList>
    <Parameter name="Strategy" type="string" value="Arlequin"/>
    <Parameter name="Continuum Calibration" type="string" value="None"/>
    <ParameterList name="Arlequin">
      <Parameter name="Overlap Start" type="double" value="3.998e-3"/>   <!-- 4d: where the mesh starts -->
      <Parameter name="Overlap End" type="double" value="9.995e-3"/>     <!-- 10d: the last particle -->
      <Parameter name="Enforcement" type="string" value="Lagrange Multipliers"/>
    </ParameterList>
    <ParameterList name="Energy Partition">
      <Parameter name="Ramp" type="string" value="Linear"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Multi-Time-Step"/>
    <ParameterList name="Multi-Time-Step">
      <Parameter name="Final Time" type="double" value="2.4e-4"/>
      <Parameter name="Time Step" type="double" value="6.0e-6"/>     <!-- s: Delta t of the continuum -->
      <Parameter name="Time Step Ratio" type="int" value="10"/>      <!-- particles: dt = 0.6 us -->
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Energy Plot" type="bool" value="true"/>  <!-- energy.png: T, U, W_ext and their balance -->
  </ParameterList>
</ParameterList>
