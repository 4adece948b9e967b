<!-- The coupled twin of bond_separates_between_outputs.xml: the 31-grain, 10-element Bridging
     Scale bar of input/coupled_axial_tension_pulse_breaks.xml with unbreakable glued bonds, pulled
     at the continuum's free end by a constant 0.3 N, more than the glue's tension limit (the Hertz
     preload F_n(delta0) = 0.115 N). The tension wave crosses the overlap, a bond opens past the
     glued overlap and the run stops. The output Interval (100000) is far beyond that step: the
     observer evaluates no step between step 0 and the stop, yet the tables must end at the last
     good step under its own number (run_scene.py checks every table against summary.json's
     steps). This is the path where the solver hands the last good state to the coupled observer
     (Stepper::keepsPreviousState). -->
<!-- expect: has separated -->
<!-- expect: at t = -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="A coupled bar pulled apart: a glued bond opens between two outputs"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="31"/>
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
          <Parameter name="Type" type="string" value="Constant"/>
          <Parameter name="Value" type="double" value="0.3"/>        <!-- N: > the preload 0.115 N -->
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
    <Parameter name="Interval" type="int" value="100000"/>
    <Parameter name="Plot" type="bool" value="false"/>
  </ParameterList>
</ParameterList>
