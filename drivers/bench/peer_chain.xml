<!-- The grainbridge side of the LAMMPS peer benchmark (drivers/bench/lammps_peer.sh,
     docs/performance.md section 9; the LAMMPS side is drivers/bench/lammps_chain.in).
     A glued Hertz-Mindlin quartz chain on the x axis (input/dem_axial_pulse.xml turned round):
     particle 0 is struck by a compressive half-sine force pulse along +x, the last particle is
     clamped, explicit central differences at a given Time Step (not checked: nothing is computed
     before the first step). The values below are those of the benchmark; the script passes
     every number again with set options (N, radius, density, moduli, overlap, pulse, step,
     final time), so this file fixes the structure and the script the numbers.
     Outputs: the tables at step 0 and at the last step only (Interval larger than any run), no
     plots, so a run measures setup, stepping and two written steps. -->
<ParameterList name="grainbridge">
  <Parameter name="Title" type="string" value="Peer benchmark: struck glued Hertz-Mindlin chain (LAMMPS comparison)"/>

  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="10000"/>
    <Parameter name="Radius" type="double" value="5.0e-4"/>
    <Parameter name="Density" type="double" value="2650.0"/>
    <Parameter name="Young's Modulus" type="double" value="2.9e10"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.25"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="5.0e-7"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp far end">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/>
      </ParameterList>
      <ParameterList name="Strike particle 0">
        <Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function">
          <Parameter name="Type" type="string" value="Half Sine Pulse"/>
          <Parameter name="Value" type="double" value="0.05"/>       <!-- N, along +x: compression -->
          <Parameter name="Duration" type="double" value="2.0e-5"/>  <!-- s -->
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Central Difference"/>
    <ParameterList name="Central Difference">
      <Parameter name="Time Step" type="double" value="1.0e-7"/>
      <Parameter name="Final Time" type="double" value="2.0e-4"/>     <!-- 2000 steps -->
      <Parameter name="Check Time Step" type="bool" value="false"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="1000000000"/>
    <Parameter name="Plot" type="bool" value="false"/>
    <Parameter name="Energy Plot" type="bool" value="false"/>
  </ParameterList>
</ParameterList>
