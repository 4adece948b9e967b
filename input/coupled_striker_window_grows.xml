<!-- A DE window that grows ahead of the wave a striker sends (issue 15; the seed's Fig. 3c). The
     bar of input/coupled_striker_hits_chain.xml made longer: 200 glued Hertz-Mindlin quartz grains
     (R = 0.5 mm, delta0 = R/1000, d = 0.9995 mm) clamped at x = 0, of which the scene models 30 as
     grains, x = 170d .. 199d, and the rest as 90 homogenized micropolar elements of h = 2d on
     x = 0 .. 180d (bridging scale, Continuum Side = Left: c = 170d, b = 178d, a = 180d). The steel
     ball of that scene hits grain 199d at 1 m/s.
     Coupling -> Refinement: wherever a bond or an element strains by 1e-6 or more (1e-3 of the
     wave's peak), the window grows so that the continuum begins at least 4 elements beyond it,
     checked every step. The wave's front runs at ~500 m/s toward x = 0; the window follows it by
     one element (2 grains) every ~90 steps: 49 changes, 31 -> 129 particle points, 91 -> 42 nodes
     by t = 200 us (window_changes.csv; the console says each). -->
<!-- Measured: the window's grains at the last step are those of the same bar all in DE (200
     grains) to 3.8e-8 of their largest displacement, the striker's record to 4e-16: the grains
     never see the overlap (driver_striker_window_coupled_striker_window_grows, with Newmark too).
     Each change keeps T + U + D to 2.8e-16 of it (the strip that becomes grains is at rest, which
     the continuum carries exactly; bound 1e-8). Checked every 400 steps with a buffer of one
     element, the wave reaches the strip first and the grains are off by 2.3 % (every 1500 steps:
     19 %): the buffer and the check interval are what keep the window ahead. -->
<!-- Time Step: given (0.05 of the full chain's dt_crit), so that the adaptive run and the full
     chain step alike; the stepper checks it against each grown model's limit. Energy: as the
     striker scene, |T + U - E_0| stays at 4.4e-4 of max(T + U), the contact's O((omega dt)^2).
     1 and 2 ranks agree to 1e-12, the changes included (ranks_agree_coupled_striker_window_grows). -->
<!-- check: max_relative_energy_error < 1e-3 -->
<!-- check: window_changes = 49 within 0 -->
<!-- check: largest_relative_window_energy_jump < 1e-8 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="A steel ball strikes a coupled glued quartz bar at 1 m/s; the DE window grows ahead of the wave"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="30"/>
    <Parameter name="Origin" type="double" value="0.169915"/>          <!-- m: 170d -->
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
      <Parameter name="Initial Velocity" type="double" value="1.0"/>     <!-- m/s toward the chain -->
      <Parameter name="Initial Gap" type="double" value="1.0e-7"/>       <!-- m: contact at t = 0.1 us -->
      <Parameter name="Motion" type="string" value="Free"/>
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
      <Parameter name="End" type="double" value="0.17991"/>         <!-- 180d = a -->
      <Parameter name="Number of Elements" type="int" value="90"/>  <!-- h = 2d -->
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
      <Parameter name="Prescribed Overlap Start" type="double" value="0.17991"/>   <!-- a = 180d -->
      <Parameter name="Ghost Overlap Start" type="double" value="0.177911"/>       <!-- b = 178d -->
      <Parameter name="Ghost Overlap End" type="double" value="0.169915"/>         <!-- c = 170d -->
    </ParameterList>
    <ParameterList name="Energy Partition">
      <Parameter name="Ramp" type="string" value="Linear"/>
    </ParameterList>
    <ParameterList name="Refinement">
      <Parameter name="Criterion" type="string" value="Axial Strain"/>
      <Parameter name="Threshold" type="double" value="1.0e-6"/>
      <Parameter name="Buffer Elements" type="int" value="4"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Central Difference"/>
    <ParameterList name="Central Difference">
      <Parameter name="Final Time" type="double" value="2.0e-4"/>
      <Parameter name="Time Step" type="double" value="4.0e-8"/>       <!-- s: 0.05 of the full chain's dt_crit -->
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="10"/>
    <Parameter name="Energy Plot" type="bool" value="true"/>
  </ParameterList>
</ParameterList>
