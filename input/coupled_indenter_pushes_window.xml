<!-- A constant-velocity indenter on the DE window of a coupled bar (issue 14): the bar of
     input/coupled_striker_hits_chain.xml (Coupling -> Continuum Side = Left: 20 homogenized
     elements on x = 0 .. 40d clamped at x = 0, 30 glued quartz grains on 30d .. 59d) and its
     steel ball as an indenter (Motion = Prescribed Velocity, q_s = -v0 t, v0 = 0.02 m/s), a slow
     penetrometer pressing grain 29. Its work, the reaction of its prescribed dof times its
     displacement, is W_ext of energy.csv: the Displacement conditions of a coupled run do work
     through io::ExternalWork with the coupled model's conditions (the modules it weighs carry the
     Force conditions only; until this scene W_ext of a moving Displacement condition in a coupled
     run was 0, and this balance was 0.996). striker.csv is the force-penetration record. -->
<!-- Maximum Overlap: the indenter travels v0 t_end = 1.2e-6 m and the grain moves away from it,
     so the overlap stays below v0 t_end - g0 = 1.1e-6 m (reached: 1.04e-7 m); the critical step
     takes the contact's Hertz tangent there (docs/theory/dem-contact.md, section 4). -->
<!-- Energy: T + U - W_ext stays constant up to central differences' O((omega dt)^2): 1.5e-5,
     3.7e-6 and 8.5e-7 of max(T + U) at Critical Step Fraction 0.2, 0.1 and 0.05 (dt^2); the
     scene runs at 0.1 (485 steps). The wave the indenter sends reaches the overlap at ~38 us and
     its reflection could not be back at the indenter before ~76 us: until t_end = 60 us the
     record is the full 60-grain chain's (driver_striker_window_coupled_indenter_pushes_window). -->
<!-- check: critical_step_method is LAPACK eigenvalue + contact stiffening bound -->
<!-- check: max_relative_energy_error < 1e-5 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="A steel indenter presses the DE window of a coupled glued quartz bar at 0.02 m/s"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="30"/>
    <Parameter name="Origin" type="double" value="2.9985e-2"/>         <!-- m: 30d -->
    <Parameter name="Radius" type="double" value="5.0e-4"/>
    <Parameter name="Density" type="double" value="2650.0"/>
    <Parameter name="Young's Modulus" type="double" value="2.9e10"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.25"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="5.0e-7"/>  <!-- m: R/1000 -->
    </ParameterList>
    <ParameterList name="Striker">
      <Parameter name="Radius" type="double" value="1.8e-4"/>
      <Parameter name="Young's Modulus" type="double" value="2.0e11"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
      <Parameter name="Mass" type="double" value="1.918e-7"/>            <!-- kg: steel, 7850 kg/m^3 -->
      <Parameter name="Initial Velocity" type="double" value="0.02"/>    <!-- m/s toward the chain -->
      <Parameter name="Initial Gap" type="double" value="1.0e-7"/>       <!-- m: contact at t = 5 us -->
      <Parameter name="Motion" type="string" value="Prescribed Velocity"/>
      <Parameter name="Maximum Overlap" type="double" value="1.1e-6"/>   <!-- m: v0 t_end - g0 -->
    </ParameterList>
  </ParameterList>

  <ParameterList name="Micropolar Continuum">
    <Parameter name="Shear Formulation" type="string" value="Reduced Integration"/>
    <ParameterList name="Material">
      <Parameter name="Elastic Constants" type="string" value="Lame"/>
      <Parameter name="Lambda" type="double" value="1.16e10"/>      <!-- Pa; replaced by the calibration -->
      <Parameter name="Mu" type="double" value="1.16e10"/>
      <Parameter name="Kappa" type="double" value="5.8e9"/>
      <Parameter name="Gamma" type="double" value="2900.0"/>
      <Parameter name="Density" type="double" value="2650.0"/>
      <Parameter name="Micro-Inertia" type="double" value="1.0e-7"/>
    </ParameterList>
    <ParameterList name="Cross Section">
      <Parameter name="Shape" type="string" value="Circular"/>
      <Parameter name="Radius" type="double" value="1.1e-5"/>       <!-- m: the glued contact disc -->
    </ParameterList>
    <ParameterList name="Mesh">
      <Parameter name="Start" type="double" value="0.0"/>
      <Parameter name="End" type="double" value="3.998e-2"/>        <!-- 40d = a -->
      <Parameter name="Number of Elements" type="int" value="20"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp left end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Nodes" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Coupling">
    <Parameter name="Strategy" type="string" value="Bridging Scale"/>
    <Parameter name="Continuum Calibration" type="string" value="Homogenized"/>
    <Parameter name="Continuum Side" type="string" value="Left"/>
    <ParameterList name="Regions">
      <Parameter name="Prescribed Overlap Start" type="double" value="3.998e-2"/>  <!-- a = 40d -->
      <Parameter name="Ghost Overlap Start" type="double" value="3.7981e-2"/>     <!-- b = 38d -->
      <Parameter name="Ghost Overlap End" type="double" value="2.9985e-2"/>       <!-- c = 30d -->
    </ParameterList>
    <ParameterList name="Energy Partition">
      <Parameter name="Ramp" type="string" value="Linear"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Central Difference"/>
    <ParameterList name="Central Difference">
      <Parameter name="Final Time" type="double" value="6.0e-5"/>
      <Parameter name="Critical Step Fraction" type="double" value="0.1"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="2"/>
    <Parameter name="Energy Plot" type="bool" value="true"/>
  </ParameterList>
</ParameterList>
