<!-- Stability at the extremes (issue 6): DE/FE stiffness contrast 1e-06 across the overlap, Bridging Scale.
     A DE/FE stiffness contrast across a real overlap (Bridging Scale, Arlequin), where no closed
    form of the displacements exists (the partition of unity shares the overlap's stiffness): the
    template input/coupled_axial_bridging_scale.xml with calibration None and every FE constant
    (Lambda, Mu, Kappa, Gamma) scaled so that k_n d / EA_FE = contrast. Static equilibrium is the
    check: the clamp of particle 0 carries the end force exactly (fx = -F), and the run converges
    with finite outputs. Arlequin from input/coupled_axial_arlequin.xml (the same chain, mesh and
    constants; Lagrange multipliers).
     Changed from the template: Coupling/Continuum Calibration = None, Micropolar Continuum/Material/Lambda = 2.5981321624202864e+17, Micropolar Continuum/Material/Mu = 2.5981321624202864e+17, Micropolar Continuum/Material/Kappa = 1.2990660812101432e+17, Micropolar Continuum/Material/Gamma = 64953304060.507164 -->
<!-- check: particles.csv id=0 fx = 0.0001 within 1e-9 -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Extreme: DE/FE stiffness contrast 1e-06 across the overlap, Bridging Scale"/>
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="11" />
    <Parameter name="Radius" type="double" value="5.0e-4" />          
    <Parameter name="Density" type="double" value="2650.0" />          
    <Parameter name="Young's Modulus" type="double" value="2.9e10" />  
    <Parameter name="Poisson's Ratio" type="double" value="0.25" />
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin" />
      <Parameter name="Initial Overlap" type="double" value="5.0e-7" /> 
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp left end">
        <Parameter name="Type" type="string" value="Displacement" />
        <Parameter name="Particles" type="Array(int)" value="{0}" />
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}" />
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Micropolar Continuum">
    <Parameter name="Shear Formulation" type="string" value="Reduced Integration" />
    <ParameterList name="Material">
      <Parameter name="Elastic Constants" type="string" value="Lame" />
      <Parameter name="Lambda" type="double" value="2.5981321624202864e+17" />      
      <Parameter name="Mu" type="double" value="2.5981321624202864e+17" />
      <Parameter name="Kappa" type="double" value="1.2990660812101432e+17" />         
      <Parameter name="Gamma" type="double" value="64953304060.507164" />
      <Parameter name="Density" type="double" value="2650.0" />
      <Parameter name="Micro-Inertia" type="double" value="1.0e-7" />
    </ParameterList>
    <ParameterList name="Cross Section">
      <Parameter name="Shape" type="string" value="Circular" />
      <Parameter name="Radius" type="double" value="1.1e-5" />       
    </ParameterList>
    <ParameterList name="Mesh">
      <Parameter name="Start" type="double" value="3.998e-3" />      
      <Parameter name="End" type="double" value="1.1994e-2" />       
      <Parameter name="Number of Elements" type="int" value="4" />
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Push right end">
        <Parameter name="Type" type="string" value="Force" />
        <Parameter name="Nodes" type="Array(int)" value="{-1}" />
        <Parameter name="Components" type="Array(string)" value="{x}" />
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Ramp" />
          <Parameter name="Value" type="double" value="-1.0e-4" />    
          <Parameter name="Ramp Time" type="double" value="1.0" />
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Coupling">
    <Parameter name="Strategy" type="string" value="Bridging Scale" />
    <Parameter name="Continuum Calibration" type="string" value="None" />
    <ParameterList name="Regions">
      <Parameter name="Prescribed Overlap Start" type="double" value="3.998e-3" />  
      <Parameter name="Ghost Overlap Start" type="double" value="5.997e-3" />       
      <Parameter name="Ghost Overlap End" type="double" value="9.995e-3" />         
    </ParameterList>
    <ParameterList name="Energy Partition">
      <Parameter name="Ramp" type="string" value="Linear" />
    </ParameterList>
  </ParameterList>
  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="NOX" />
    <ParameterList name="Load Stepping">
      <Parameter name="Number of Steps" type="int" value="5" />
      <Parameter name="Final Time" type="double" value="1.0" />
    </ParameterList>
    <ParameterList name="Newton">
      <Parameter name="Relative Tolerance" type="double" value="1.0e-10" />
    </ParameterList>
  </ParameterList>
</ParameterList>
