<!-- Central differences at 1.01 of the computed critical step, which the scene says it knows
     (Allow Unstable Time Step): the highest mode grows by |lambda| = 1.33 per step (omega dt =
     2.02). The velocities overflow the kinetic energy first (after ~1300 steps), before any
     displacement is non-finite. The run must stop there, naming the step and what overflowed,
     with the steps before it written and finite (nothing non-finite in any table). Linear bonds:
     a Hertz-Mindlin bond would separate first (tests/driver/stopping_scenes/bond_breaks.xml). -->
<!-- expect: in step -->
<!-- expect: non-finite mechanical energy -->
<!-- expect: largest at DE chain: dof -->
<ParameterList name="grainbridge">
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="5"/>
    <ParameterList name="Bond">
      <Parameter name="Law" type="string" value="Linear"/>
    </ParameterList>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp"><Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/></ParameterList>
      <ParameterList name="Push"><Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y}"/>
        <ParameterList name="Function"><Parameter name="Type" type="string" value="Constant"/>
          <Parameter name="Value" type="double" value="1.0e-3"/></ParameterList></ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Piro"><Parameter name="Solver Type" type="string" value="Central Difference"/>
    <ParameterList name="Central Difference">
      <Parameter name="Critical Step Fraction" type="double" value="1.01"/>
      <Parameter name="Allow Unstable Time Step" type="bool" value="true"/>
      <Parameter name="Final Time" type="double" value="1.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output"><Parameter name="Interval" type="int" value="100"/></ParameterList>
</ParameterList>
