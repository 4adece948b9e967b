<!-- A glued Hertz-Mindlin chain pulled apart dynamically: a constant 0.3 N on the free end, more
     than the glue's tension limit (the Hertz preload F_n(delta0) = 0.115 N), so the end bond opens
     past the glued overlap within some hundred explicit steps and the run stops. The output
     Interval (100000) is far beyond that step: the observer evaluates no step between step 0 and
     the stop, yet the tables must end at the last good step under its own number (run_scene.py
     checks every table against summary.json's steps: exit 3 writes the last good state). -->
<!-- expect: has separated -->
<!-- expect: at t = -->
<ParameterList name="grainbridge">
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="5"/>
    <Parameter name="Radius" type="double" value="5.0e-4"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Hertz-Mindlin"/>
      <Parameter name="Initial Overlap" type="double" value="5.0e-7"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp"><Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/></ParameterList>
      <ParameterList name="Pull"><Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function"><Parameter name="Type" type="string" value="Constant"/>
          <Parameter name="Value" type="double" value="0.3"/></ParameterList></ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Piro">
    <Parameter name="Solver Type" type="string" value="Central Difference"/>
    <ParameterList name="Central Difference">
      <Parameter name="Final Time" type="double" value="1.0e-3"/>
      <Parameter name="Critical Step Fraction" type="double" value="0.5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="int" value="100000"/>
  </ParameterList>
</ParameterList>
