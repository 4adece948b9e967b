<!-- A Table load whose times go back: refused before the first step, naming the parameter. -->
<!-- expect: Function->Times" is not strictly increasing: entry 2 -->
<ParameterList name="grainbridge">
  <ParameterList name="Discrete Elements">
    <Parameter name="Number of Particles" type="int" value="3"/>
    <ParameterList name="Boundary Conditions">
      <ParameterList name="Clamp"><Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Particles" type="Array(int)" value="{0}"/>
        <Parameter name="Components" type="Array(string)" value="{x, y, rotation}"/></ParameterList>
      <ParameterList name="Push"><Parameter name="Type" type="string" value="Force"/>
        <Parameter name="Particles" type="Array(int)" value="{-1}"/>
        <Parameter name="Components" type="Array(string)" value="{x}"/>
        <ParameterList name="Function"><Parameter name="Type" type="string" value="Table"/>
          <Parameter name="Times" type="Array(double)" value="{0.0, 0.5, 0.4}"/>
          <Parameter name="Values" type="Array(double)" value="{0.0, 1.0e-3, 2.0e-3}"/></ParameterList></ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
