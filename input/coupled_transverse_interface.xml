<!-- The seed's example (Figs. 4 and 5), transverse case: 11 glued quartz grains followed by 4 micropolar
     elements, tied at one point (the Interface baseline).
     Particle spacing d = 2R - delta0 = 0.9995 mm; no overlap: the mesh starts at the last
     particle (x = 10d) and runs to 18d in 4 elements of 2d; node 0 shares the dofs of particle 10.
     This is the sharp interface whose artificial boundary effect the overlap methods remove.
     The continuum is homogenized from the chain (docs/theory/calibration.md): its section is the
     glued contact disc (radius 1.1e-5 m < a = 1.118e-5 m), kappa = mu/2, so that uniform stretch,
     shear and curvature carry the chain's energy. Swap the strategy or the calibration with e.g.
       grainbridge input/coupled_transverse_interface.xml \-\-set "Coupling/Continuum Calibration=None"
     (the uncalibrated continuum; to change the strategy, use the scene of that strategy: see
     docs/scenes.md). -->
<!-- Physics check (tests/driver/run_scene.py) against the full-DE chain of 18 bonds (closed form,
     see coupled_transverse_bridging_scale.xml): v(18d) = -1.79554e-5 m, theta(18d) = -1.49819e-3 rad;
     two-spacing elements ~0.3 %: allowed 1e-2 on v, 2e-3 on theta. -->
<!-- check: nodes.csv id=-1 v = -1.795539739678829e-05 within 1e-2 -->
<!-- check: nodes.csv id=-1 theta = -1.4981871345467108e-03 within 2e-3 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Seed Fig. 5, transverse: interface coupling of 11 grains and 4 elements"/>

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
    <ParameterList name="Material">
      <Parameter name="Elastic Constants" type="string" value="Lame"/>
      <Parameter name="Lambda" type="double" value="1.16e10"/>      <!-- Pa; replaced by the calibration -->
      <Parameter name="Mu" type="double" value="1.16e10"/>
      <Parameter name="Kappa" type="double" value="5.8e9"/>         <!-- kappa/mu = 1/2 (>= 1/3 needed) -->
      <Parameter name="Gamma" type="double" value="2900.0"/>
      <Parameter name="Density" type="double" value="2650.0"/>
      <Parameter name="Micro-Inertia" type="double" value="1.0e-7"/>
    </ParameterList>
    <ParameterList name="Cross Section">
      <Parameter name="Shape" type="string" value="Circular"/>
      <Parameter name="Radius" type="double" value="1.1e-5"/>       <!-- m: the glued contact disc -->
    </ParameterList>
    <ParameterList name="Mesh">
      <Parameter name="Start" type="double" value="9.995e-3"/>      <!-- 10d: the last particle -->
      <Parameter name="End" type="double" value="1.7991e-2"/>       <!-- 18d -->
      <Parameter name="Number of Elements" type="int" value="4"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Shear right end">
        <Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Nodes" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{y}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Ramp"/>
          <Parameter name="Value" type="double" value="-1.0e-7"/>    <!-- N: the glued chain bends through its contact disc only -->
          <Parameter name="Ramp Time" type="double" value="1.0"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Coupling">
    <Parameter name="Strategy" type="string" value="Interface"/>
    <Parameter name="Continuum Calibration" type="string" value="Homogenized"/>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="NOX"/>
    <ParameterList name="Load Stepping">
      <Parameter name="Number of Steps" type="int" value="5"/>
      <Parameter name="Final Time" type="double" value="1.0"/>
    </ParameterList>
    <ParameterList name="Newton">
      <!-- The glue preload (0.115 N per bond) cancels in every internal force, and the longer
           lever of this 18d cantilever raises the round-off of the moment balance: Newton stalls
           at ~5e-16 N, 2.5e-8 of the 2e-8 N load step. 1e-7 is the tightest tolerance above
           that floor. -->
      <Parameter name="Relative Tolerance" type="double" value="1.0e-7"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
