<!-- expect: exceeds the critical step -->
<!-- expect: Allow Unstable Time Step -->
<ParameterList name="grainbridge">
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="5"/>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp"><Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/></ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Piro"><Parameter name="Solver Type" type="string" value="Central Difference"/>
    <ParameterList name="Central Difference"><Parameter name="Critical Step Fraction" type="double" value="1.01"/></ParameterList>
  </ParameterList>
</ParameterList>
