<!-- A heterogeneous glued chain (issue 14, item 2): 16 quartz-like Hertz-Mindlin spheres whose
     radius (Normal, 10 % spread, truncated at 3 sigma), Young's modulus (Lognormal, 20 % spread of
     ln E), Poisson's ratio (Uniform [0.2, 0.3]) and bond tensile strength (Weibull, modulus 8) are
     drawn from Seed 2026; clamped at particle 0 and pulled slowly along x at particle 15 until a
     bond breaks. Quasi-statically every bond carries the same tension F; bond i breaks when
     F / (pi a0_i^2) reaches its own strength sigma_c,i, with its glued disc a0_i^2 = R*_i delta0,
     so the first to break is argmin_i sigma_c,i pi R*_i delta0 of the realized chain
     (realized_chain.csv): the check below recomputes that from the file. -->
<!-- The realized means lie within 5 standard errors (sd / sqrt(N), N = 16 particles) of the
     distributions' closed-form means: radius 5e-4 m (the truncated normal is symmetric; sd
     0.987 x 5e-5, so 5 SE = 6.2e-2 relative), E = 2.9e10 exp(0.02) = 2.9586e10 Pa (sd 0.202 of
     the mean, 5 SE = 0.25), nu 0.25 (sd 0.0289, 5 SE = 0.145 relative). The same seed gives the same
     chain on 1 and 2 ranks (ranks_agree: realized_chain.csv byte for byte, the run to 1e-12). -->
<!-- The first break releases the chain suddenly and its release waves overshoot the static tension
     (as in dem_chain_breaks_at_weakest_bond, whose bonds have 33 % margins; here the random strengths
     leave a few percent): three more bonds break in the ringing, four in all (bonds 8, 0, 14, 7 in
     this order) at Critical Step Fraction 0.25, 0.1, 0.05, 0.025 and 0.0125. The balance
     |T + U + D - W_ext - E_0| / max(T + U) rings with the breaks, bounded and O(dt^2): 2.1e-3,
     3.8e-4, 9.1e-5, 2.3e-5, 5.9e-6 at those fractions (bond 14 is next to the pulled particle: its
     reaction's work closes the breaking step on the glued force too, docs/theory/dem-bonds.md 6.4).
     Before each breaking step closed on the glued force a fifth, step-dependent bond broke and the
     balance was first order (6.9e-3 at 0.1). The scene runs at 0.1 (20127 steps, 1 s). The ramp
     takes ~18 periods of the chain's lowest mode: the tension is uniform to far better than the
     9 % between the two weakest bonds' F*. -->
<!-- check: weakest_bond_breaks_first delta0 = 2.5e-7 -->
<!-- check: realized_radius_mean = 5.0e-4 within 6.2e-2 -->
<!-- check: realized_youngs_modulus_mean = 2.9586e10 within 0.25 -->
<!-- check: realized_poissons_ratio_mean = 0.25 within 0.145 -->
<!-- check: realized_seed = 2026 within 0 -->
<!-- check: max_relative_energy_error < 5e-4 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="A heterogeneous glued 16-particle chain pulled until its weakest bond breaks"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="16"/>
    <Parameter name="Seed" type="int" value="2026"/>
    <Parameter name="Density" type="double" value="2650.0"/>
    <ParameterList name="Radius Distribution">
      <Parameter name="Type" type="string" value="Normal"/>
      <Parameter name="Mean" type="double" value="5.0e-4"/>                <!-- m -->
      <Parameter name="Standard Deviation" type="double" value="5.0e-5"/>
      <Parameter name="Truncation" type="double" value="3.0"/>             <!-- radii in [3.5e-4, 6.5e-4] m -->
    </ParameterList>
    <ParameterList name="Young's Modulus Distribution">
      <Parameter name="Type" type="string" value="Lognormal"/>
      <Parameter name="Log Mean" type="double" value="24.090562"/>         <!-- ln 2.9e10 -->
      <Parameter name="Log Standard Deviation" type="double" value="0.2"/>
    </ParameterList>
    <ParameterList name="Poisson's Ratio Distribution">
      <Parameter name="Type" type="string" value="Uniform"/>
      <Parameter name="Lower Bound" type="double" value="0.2"/>
      <Parameter name="Upper Bound" type="double" value="0.3"/>
    </ParameterList>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="2.5e-7"/>    <!-- m -->
      <Parameter name="Breakable" type="bool" value="true"/>
      <ParameterList name="Tensile Strength Distribution">
        <Parameter name="Type" type="string" value="Weibull"/>
        <Parameter name="Weibull Modulus" type="double" value="8.0"/>
        <Parameter name="Scale" type="double" value="8.0e7"/>           <!-- Pa -->
      </ParameterList>
      <Parameter name="Shear Strength" type="double" value="8.0e8"/>     <!-- Pa: no shear here -->
      <Parameter name="Friction Coefficient" type="double" value="0.5"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp left end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/>
      </ParameterList>
      <ParameterList name="Pull right end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Smooth Ramp"/>
          <Parameter name="Value" type="double" value="1.6e-6"/>    <!-- m -->
          <Parameter name="Ramp Time" type="double" value="3.0e-3"/>  <!-- s: ~18 lowest periods -->
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Central Difference"/>
    <ParameterList name="Central Difference">
      <Parameter name="Final Time" type="double" value="2.2e-3"/>
      <Parameter name="Critical Step Fraction" type="double" value="0.1"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="100"/>
  </ParameterList>
</ParameterList>
