<!-- Bond failure inside the DE window of a coupled bar (issue 14): 31 glued Hertz-Mindlin quartz
     grains (R = 0.5 mm, delta0 = R/1000, spacing d = 2R - delta0 = 0.9995 mm), clamped at particle
     0, overlapped by 10 micropolar elements of 2d from x = 20d to 40d (bridging scale, homogenized
     continuum):
       B^DE      [0, 20d)    particles only: bonds 0..19
       B-hat^h   [20d, 22d]  node 0 follows the particles
       B-tilde^h (22d, 30d]  particles 23..30 are ghosts of the continuum
       B-bar^h   (30d, 40d]  continuum only; node 10 carries the load
     A 20 us half-sine pull of P = 1.05e-2 N on node 10 runs left (c = d sqrt(k_n/m) = 499 m/s,
     k_n = 2 E* sqrt(R* delta0) the glued bond's tangent), through the overlap into the particles,
     and reflects at the clamp, where incident and reflected tension add up to 2P. The bonds'
     tensile strength sigma_c = 4e7 Pa gives F* = sigma_c pi R* delta0 = 1.571e-2 N = 1.496 P
     (Potyondy-Cundall on the glued disc, docs/theory/dem-bonds.md): no bond breaks on the way in
     (tension P), bond 0 breaks at the clamp as the reflection builds up (2P > F*), and the release
     of its tension sends an unloading wave to the right, so no other bond breaks.
     The overlap's bonds would break at the same deformation as in a full chain; their dissipation
     would enter with their weight (WeightedCellKernel). Damage belongs in B^DE, where the window
     is: the continuum has no failure. -->
<!-- When: the pull enters the chain at x = 40d; bond 0 sits at x = d/2, so its tension is
     P [sin(pi (t - t_i)/tau) + sin(pi (t - t_r)/tau)], t_i = 39.5 d/c, t_r = 40.5 d/c (incident and
     reflected), which reaches F* = 1.496 P at t* = 85.59 us (long waves at c, the overlap
     transparent). Measured 85.47 us (-0.14 %); asserted within 1 %: the step brackets t* to
     dt = 0.13 us (0.15 %), the rest is the dispersion of the 20 us pulse in the chain and the
     continuum and the overlap's reflection. -->
<!-- How much: the break releases bond 0's stored energy at the breaking force F_b (break_energy
     of energy.csv): with C = E* sqrt(R*), delta_b = ((F_n(delta0) - F_b) / (4/3 C))^(2/3),
     U_b = V(delta_b) - V(delta0) + F_n(delta0) (delta0 - delta_b), V = 8/15 C delta^(5/2). At
     F_b = F*: 3.6832658e-10 J. The tension grows by 1.8 % of F* per step at t*, so F_b exceeds F*
     by at most that and U_b (~ F_b^2 / 2k_n at F*/F_n(delta0) = 0.14) by at most 3.6 %: asserted
     within 4e-2, measured +1.5 % (+6.1 %, +0.97 %, +0.08 % at Critical Step Fraction 0.2, 0.05,
     0.025: it converges to the closed form). -->
<!-- Balance: T + U + D - W_ext stays within 5.4e-5 of max(T + U) until the break and within
     1.4e-4 after it: central differences' O((omega dt)^2) oscillation on the vibration the break
     releases (3.5e-5, 8.6e-6, 2.2e-6 at 0.05, 0.025, 0.0125). The breaking step closes on the
     glued force and the next opens on the contact's (docs/theory/dem-bonds.md §6.4); with the
     contact's force in both the break cost a first-order 4.3e-3 here. 1 and 2 ranks agree to
     1e-12, which bond broke and when included (ranks_agree_coupled_axial_tension_pulse_breaks). -->
<!-- check: failed_bonds = 1 within 0 -->
<!-- check: first_failure bond = 0 at time = 8.559021e-5 within 1e-2 -->
<!-- check: dissipated_energy = 3.6832657828480685e-10 within 4e-2 -->
<!-- check: max_relative_energy_error < 2e-4 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="A tension pulse through a coupled bar breaks the bond at the clamp"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="31"/>
    <Parameter name="Radius" type="double" value="5.0e-4"/>          <!-- m -->
    <Parameter name="Density" type="double" value="2650.0"/>          <!-- kg/m^3, quartz -->
    <Parameter name="Young's Modulus" type="double" value="2.9e10"/>  <!-- Pa, quartz (seed) -->
    <Parameter name="Poisson's Ratio" type="double" value="0.25"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="5.0e-7"/> <!-- m: delta0 = R/1000 -->
      <Parameter name="Breakable" type="bool" value="true"/>
      <Parameter name="Tensile Strength" type="double" value="4.0e7"/>   <!-- Pa: F* = 1.5 P -->
      <Parameter name="Shear Strength" type="double" value="4.0e8"/>     <!-- Pa: no shear here -->
      <Parameter name="Friction Coefficient" type="double" value="0.5"/>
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
      <Parameter name="Start" type="double" value="1.999e-2"/>      <!-- 20d -->
      <Parameter name="End" type="double" value="3.998e-2"/>        <!-- 40d -->
      <Parameter name="Number of Elements" type="int" value="10"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Pull right end">
        <Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Nodes" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Half Sine Pulse"/>
          <Parameter name="Value" type="double" value="1.05e-2"/>    <!-- N: P = F* / 1.5 -->
          <Parameter name="Duration" type="double" value="2.0e-5"/>  <!-- s: 10 d long at 499 m/s -->
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Coupling">
    <Parameter name="Strategy" type="string" value="Bridging Scale"/>
    <Parameter name="Continuum Calibration" type="string" value="Homogenized"/>
    <ParameterList name="Regions">
      <Parameter name="Prescribed Overlap Start" type="double" value="1.999e-2"/>  <!-- a = 20d -->
      <Parameter name="Ghost Overlap Start" type="double" value="2.1989e-2"/>     <!-- b = 22d -->
      <Parameter name="Ghost Overlap End" type="double" value="2.9985e-2"/>       <!-- c = 30d -->
    </ParameterList>
    <ParameterList name="Energy Partition">
      <Parameter name="Ramp" type="string" value="Linear"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Central Difference"/>
    <ParameterList name="Central Difference">
      <Parameter name="Final Time" type="double" value="1.2e-4"/>
      <Parameter name="Critical Step Fraction" type="double" value="0.1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="10"/>
    <Parameter name="Energy Plot" type="bool" value="true"/>
  </ParameterList>
</ParameterList>
