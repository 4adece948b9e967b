<!-- A striker hits the DE window of a coupled bar (issue 14): the mirrored layout, Coupling ->
     Continuum Side = Left. A glued Hertz-Mindlin quartz chain of 60 grains (R = 0.5 mm,
     delta0 = R/1000, d = 2R - delta0 = 0.9995 mm, clamped at x = 0) is modelled as 30 grains on
     the right, x = 30d .. 59d, and 20 homogenized micropolar elements of 2d on the left,
     x = 0 .. 40d, clamped at node 0 (bridging scale):
       B-bar^h   [0, 30d)    continuum only
       B-tilde^h [30d, 38d)  particles 0..7 are ghosts of the continuum
       B-hat^h   [38d, 40d]  nodes 19, 20 follow particles 8..10
       B^DE      (40d, 59d]  particles 11..29, and the striker (point 30) beyond them
     A steel ball (R_s = 0.18 mm, E_s = 2e11 Pa, nu_s = 0.3, m_s = 1.918e-7 kg, 0.14 of a grain)
     flies at v0 = 1 m/s into particle 29 from +x (Discrete Elements -> Striker; with the
     continuum on the Right it would start in the continuum and is refused). The compression
     wave it sends into the chain (~500 m/s) crosses the overlap at ~40 us and goes on in the
     continuum; the striker leaves after one contact. striker.csv / striker.png hold its record,
     the last row of particles.csv its state (role striker). -->
<!-- Hertz (Johnson 1985, 11.24-11.25; Striker::hertzContactDuration), for two free spheres:
     E* = 2.7117e10 Pa, R* = 1.3235e-4 m, m* = m_s m_p / (m_s + m_p) = 1.6851e-7 kg,
     delta_max = (15 m* v0^2 / (16 E* sqrt(R*)))^(2/5) = 7.6172e-7 m,
     t_c = 2 (2/5) B(2/5, 1/2) delta_max / v0 = 2.2419e-6 s, and the striker rebounds at
     v0 (m_p - m_s) / (m_p + m_s) = 0.75711 m/s. The struck grain is glued to the chain, whose
     bonds push back while the contact lasts: the grain acts heavier than m_p, between the free
     grain (Hertz) and a rigid chain (m* = m_s: t_c = 2.3611e-6 s, +5.3 %, full rebound, +32 %).
     Measured: t_c +0.69 %, delta_max +0.03 %, rebound +1.3 % (with the bonds' preload 100 times
     smaller, delta0 = R/1e5, t_c comes within 0.07 %: the rest is the chain). Asserted: 1.5e-2,
     5e-3 (the overlap is sampled every 2 steps, 1/26 of t_c: the sampled peak may lie 1.8e-3
     below the true one) and 3e-2. The contact is over long before the wave reaches the overlap,
     so the coupled run's striker.csv equals the full 60-grain chain's (input/ has no such scene;
     docs/performance.md, "The striker in a coupled bar") to round-off. -->
<!-- Energy: nothing does work (the clamp does not move): T + U stays 1/2 m_s v0^2 = 9.59e-8 J
     up to central differences' O((omega dt)^2) oscillation, which the stiff short contact
     dominates: 2.0e-3 of max(T + U) at Critical Step Fraction 0.1, 5.1e-4 at 0.05 (dt^2), the
     scene's (2335 steps). 1 and 2 ranks agree to 1e-12 (ranks_agree_coupled_striker_hits_chain). -->
<!-- check: critical_step_method is LAPACK eigenvalue + contact stiffening bound -->
<!-- check: max_relative_energy_error < 1e-3 -->
<!-- check: external_work < 1e-30 -->
<!-- check: striker contact_duration = 2.2419452e-06 within 1.5e-2 -->
<!-- check: striker max_overlap = 7.6171784e-07 within 5e-3 -->
<!-- check: striker rebound_velocity = -0.75711323 within 3e-2 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="A steel ball strikes the DE window of a coupled glued quartz bar at 1 m/s"/>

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
      <Parameter name="Final Time" type="double" value="1.0e-4"/>
      <Parameter name="Critical Step Fraction" type="double" value="0.05"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="2"/>
    <Parameter name="Energy Plot" type="bool" value="true"/>
  </ParameterList>
</ParameterList>
