<!-- Bonds near the impact break (issue 14: "a rigid striker hitting a ... glued chain hard enough to
     break bonds near the impact: ... coupled (DE window where the bonds break, homogenized
     continuum beyond)"). The layout of input/coupled_striker_hits_chain.xml (Continuum Side =
     Left: 20 homogenized elements on x = 0 .. 40d clamped at x = 0, 30 grains on 30d .. 59d, the
     overlap on [30d, 40d]), its striker at v0 = 0.1 m/s, and breakable bonds of a weak cement,
     sigma_c = 6e6 Pa: F* = sigma_c pi R* delta0 = 2.356e-3 N (Potyondy-Cundall on the glued disc,
     docs/theory/dem-bonds.md). The striker's push leaves the end grains ringing behind the
     compression wave (a discrete chain's dispersive tail alternates compression and tension), and
     the tension breaks bond 28 (grains 28-29, next to the impact) at 9.09 us, then bonds 26, 22
     and 13 as the tail runs into the chain, each break releasing the grains beyond it: four
     bonds, all in B^DE (x > 40d), none in the overlap, before the wave reaches the continuum. -->
<!-- Against the full chain: the 60-grain chain (particles 0..59, clamped at 0: the same bar all in
     DE) breaks bonds 58, 56, 52 and 43, the same bonds at the same steps (9.0909, 13.986, 23.507,
     43.464 us) and no other within 100 us (docs/performance.md, "The striker in a coupled bar"):
     until the wave reaches the overlap the window's dynamics is the chain's to round-off. A step
     is 5.4e-8 s (5.9e-3 of 9.09 us): asserted within 1e-3, the same step.
     Not everything is this clean: with sigma_c = 1e7 the full chain keeps every bond, but the
     coupled run breaks bonds 9 and 10 of the overlap (x = 39d, 40d, at the end a of B-hat) at
     52 and 58 us, when the wave crosses it: the impact's pulse is ~2d long (3.6 us at ~500 m/s),
     no longer than an element, so the mesh cannot carry it and the overlap reflects part of it
     (docs/theory/coupling.md section 8.1 measures that reflection; the handshake damping of
     section 8 is the remedy the code has). Damage belongs in B^DE, far enough from the overlap
     that the tension which breaks bonds does not reach it. -->
<!-- How much: each break releases the bond's stored energy at the breaking force F_b (break_energy
     of energy.csv): with C = E* sqrt(R*), delta_b = ((F_n(delta0) - F_b) / (4/3 C))^(2/3),
     U_b = V(delta_b) - V(delta0) + F_n(delta0) (delta0 - delta_b), V = 8/15 C delta^(5/2); at
     F_b = F*: U_b = 8.0630e-12 J, 4 U_b = 3.2252e-11 J. F_b exceeds F* by the tension's growth over
     the breaking step: measured +1.7, +2.0, +0.5, +0.5 % per bond, +1.2 % in all; asserted
     within 3e-2. Balance: T + U + D - W_ext within 3.0e-4 of max(T + U): central differences'
     O((omega dt)^2) on the striker's contact and the breaks' vibration (7.6e-5, 1.9e-5, 4.6e-6 at
     Critical Step Fraction 0.025, 0.0125, 0.00625); each breaking step closes on the glued force
     (docs/theory/dem-bonds.md section 6.4; 5.4e-4 before). -->
<!-- check: failed_bonds = 4 within 0 -->
<!-- check: first_failure bond = 28 at time = 9.0909091e-06 within 1e-3 -->
<!-- check: dissipated_energy = 3.2252169e-11 within 3e-2 -->
<!-- check: max_relative_energy_error < 4e-4 -->
<!-- check: external_work < 1e-30 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="A steel ball strikes a coupled bar and breaks bonds of its DE window"/>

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
      <Parameter name="Breakable" type="bool" value="true"/>
      <Parameter name="Tensile Strength" type="double" value="6.0e6"/>   <!-- Pa: F* = 2.356e-3 N -->
      <Parameter name="Shear Strength" type="double" value="6.0e8"/>     <!-- Pa: no shear here -->
      <Parameter name="Friction Coefficient" type="double" value="0.5"/>
    </ParameterList>
    <ParameterList name="Striker">
      <Parameter name="Radius" type="double" value="1.8e-4"/>
      <Parameter name="Young's Modulus" type="double" value="2.0e11"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
      <Parameter name="Mass" type="double" value="1.918e-7"/>            <!-- kg: steel, 7850 kg/m^3 -->
      <Parameter name="Initial Velocity" type="double" value="0.1"/>     <!-- m/s toward the chain -->
      <Parameter name="Initial Gap" type="double" value="1.0e-7"/>       <!-- m: contact at t = 1 us -->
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
