<!-- expect: Piro Solver -->
<ParameterList name="grainbridge">
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="3"/>
  </ParameterList>
  <ParameterList name="Piro"><Parameter name="Piro Solver" type="string" value="Velocity Verlet"/></ParameterList>
</ParameterList>
