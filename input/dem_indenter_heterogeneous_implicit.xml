<!-- A slow indenter on a heterogeneous chain, solved implicitly (issue 14, "a slow indenter
     (quasi-static) on the same chain, solved implicitly where it converges"): the steel ball of
     dem_indenter_quasi_static_implicit.xml pressed at 1 mm/s into the free end of a clamped
     glued quartz chain of 100 grains whose radius, modulus, Poisson's ratio and bond strength are
     those of the striker trade study's chains (drivers/study/grainbridge-striker-trade, HETERO:
     radius Normal, 5 % sd truncated at 3 sd; ln E Normal, sd 0.1; nu Uniform [0.2, 0.3];
     tensile strength Normal, 10 % sd), seeded here. The chain's lowest period (fixed-free,
     4 L / c, L = 0.1 m, c ~ 500 m/s) is about 0.8 ms; the push lasts 0.1 s, ~125 of them, so the
     chain follows it quasi-statically. Trapezoidal Newmark with NOX at 100 us steps, 146 times
     the explicit critical step (0.685 us): 1000 steps. The chain is in compression: no bond breaks
     (Potyondy-Cundall bonds fail in tension and shear). -->
<!-- The check: the force-travel record against the static solution, the contact and the 99
     glued bonds as Hertz springs in series carrying one force, each bond with its own E* sqrt(R*)
     from realized_chain.csv (run_scene.py, check_static_indentation). Measured: largest
     |F - F_static| = 1.9e-3 of the largest force (0.475 N at the end); the mean grain's static
     solution would be 9.8e-3 off, so the check sees the heterogeneity. Asserted 5e-3. Energy:
     T + U + D - W_ext within 4.9e-7 of max(T + U). 4054 Newton iterations. -->
<!-- check: static_indentation within 5e-3 -->
<!-- check: max_relative_energy_error < 1e-6 -->
<!-- check: failed_bonds = 0 within 0 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="A steel indenter presses a heterogeneous glued 100-grain quartz chain at 1 mm/s, implicitly"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="100"/>
    <Parameter name="Seed" type="int" value="14"/>
    <Parameter name="Density" type="double" value="2650.0"/>
    <ParameterList name="Radius Distribution">
      <Parameter name="Type" type="string" value="Normal"/>
      <Parameter name="Mean" type="double" value="5.0e-4"/>                <!-- m -->
      <Parameter name="Standard Deviation" type="double" value="2.5e-5"/>
      <Parameter name="Truncation" type="double" value="3.0"/>
    </ParameterList>
    <ParameterList name="Young's Modulus Distribution">
      <Parameter name="Type" type="string" value="Lognormal"/>
      <Parameter name="Log Mean" type="double" value="24.090562"/>         <!-- ln 2.9e10 -->
      <Parameter name="Log Standard Deviation" type="double" value="0.1"/>
    </ParameterList>
    <ParameterList name="Poisson's Ratio Distribution">
      <Parameter name="Type" type="string" value="Uniform"/>
      <Parameter name="Lower Bound" type="double" value="0.2"/>
      <Parameter name="Upper Bound" type="double" value="0.3"/>
    </ParameterList>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="5.0e-7"/>    <!-- m: 1e-3 R -->
      <Parameter name="Breakable" type="bool" value="true"/>
      <ParameterList name="Tensile Strength Distribution">
        <Parameter name="Type" type="string" value="Normal"/>
        <Parameter name="Mean" type="double" value="6.0e6"/>               <!-- Pa: the weak cement of the trade study -->
        <Parameter name="Standard Deviation" type="double" value="6.0e5"/>
        <Parameter name="Truncation" type="double" value="3.0"/>
      </ParameterList>
      <Parameter name="Shear Strength" type="double" value="1.0e9"/>     <!-- Pa -->
      <Parameter name="Friction Coefficient" type="double" value="0.5"/>
    </ParameterList>
    <ParameterList name="Striker">
      <Parameter name="Radius" type="double" value="1.0e-3"/>
      <Parameter name="Young's Modulus" type="double" value="2.0e11"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
      <Parameter name="Mass" type="double" value="3.2882e-5"/>            <!-- kg: steel, 7850 kg/m^3 -->
      <Parameter name="Initial Velocity" type="double" value="1.0e-3"/>  <!-- m/s toward the chain -->
      <Parameter name="Initial Gap" type="double" value="1.0e-6"/>       <!-- m: contact at t = 1 ms -->
      <Parameter name="Motion" type="string" value="Prescribed Velocity"/>
      <Parameter name="Maximum Overlap" type="double" value="9.9e-5"/>   <!-- m: v0 t_end - g0; a bound the run checks -->
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp left end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Newmark"/>
    <!-- A chain's tangent is block-tridiagonal: a direct solve (Amesos2 KLU2, one rank) costs
         O(n) and no preconditioner set-up per Newton iteration; 2.5 times faster here than the
         default Belos GMRES with Ifpack2 ILU (docs/performance.md, section 10). -->
    <ParameterList name="Stratimikos">
      <Parameter name="Linear Solver Type" type="string" value="Amesos2"/>
    </ParameterList>
    <ParameterList name="Newmark">
      <Parameter name="Final Time" type="double" value="0.1"/>
      <Parameter name="Time Step" type="double" value="1.0e-4"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="20"/>
  </ParameterList>
</ParameterList>
