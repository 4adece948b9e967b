<!-- A slow indenter solved implicitly (issue 14, "a slow indenter (quasi-static) on the same chain,
     solved implicitly where it converges"): the steel ball of dem_indenter_pushes_chain.xml pressed
     into the free end of the clamped 30-grain glued quartz chain at v0 = 0.2 mm/s (Motion =
     Prescribed Velocity) for 20 ms, 4 um of travel. The chain's lowest period (fixed-free,
     4 L / c with c ~ 500 m/s) is about 0.24 ms, so the push lasts ~80 of them and the chain follows it
     quasi-statically. Trapezoidal Newmark with NOX takes steps of 20 us, 19 times the explicit
     critical step (1.06 us): 1000 steps, 2-3 Newton iterations each. -->
<!-- The check: the force-travel record against the static solution, the contact and the 29 glued
     bonds as Hertz springs in series carrying the same force (run_scene.py,
     check_static_indentation, from this file's inputs alone). Measured: largest |F - F_static|
     = 2.5e-3 of the largest force (inertia: the same push explicitly at Critical Step Fraction
     0.1, 188,000 steps, differs from the static solution as much); asserted 5e-3. Energy:
     T + U - W_ext within 4.9e-7 of max(T + U) (docs/verification.md, "A striking body"). -->
<!-- check: static_indentation within 5e-3 -->
<!-- check: max_relative_energy_error < 1e-6 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="A steel indenter presses a glued 30-grain quartz chain at 0.2 mm/s, implicitly"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="30"/>
    <Parameter name="Radius" type="double" value="5.0e-4"/>
    <Parameter name="Density" type="double" value="2650.0"/>
    <Parameter name="Young's Modulus" type="double" value="2.9e10"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.25"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="5.0e-7"/>   <!-- m: 1e-3 R -->
    </ParameterList>
    <ParameterList name="Striker">
      <Parameter name="Radius" type="double" value="1.0e-3"/>
      <Parameter name="Young's Modulus" type="double" value="2.0e11"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
      <Parameter name="Mass" type="double" value="3.2882e-5"/>            <!-- kg: steel, 7850 kg/m^3 -->
      <Parameter name="Initial Velocity" type="double" value="2.0e-4"/>  <!-- m/s toward the chain -->
      <Parameter name="Initial Gap" type="double" value="1.0e-7"/>       <!-- m: contact at t = 0.5 ms -->
      <Parameter name="Motion" type="string" value="Prescribed Velocity"/>
      <Parameter name="Maximum Overlap" type="double" value="3.9e-6"/>   <!-- m: v0 t_end - g0; a bound the run checks -->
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
    <ParameterList name="Newmark">
      <Parameter name="Final Time" type="double" value="2.0e-2"/>
      <Parameter name="Time Step" type="double" value="2.0e-5"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="10"/>
  </ParameterList>
</ParameterList>
