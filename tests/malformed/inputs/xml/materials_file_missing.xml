<case name="mesh3d" dimensions="3">
  <materials file="materials/not_there.xml"/>
  <geometry dp="0.02" domain_min="-0.1 -0.1 -0.1" domain_max="0.5 0.5 0.5">
    <box role="boundary" min="0 0 0" max="0.4 0.4 0.4" open="top" layers="2"/>
    <box role="fluid" min="0 0 0" max="0.2 0.4 0.1"/>
    <mesh role="body" name="rock" file="meshes/cube.stl" units="m" material="granite" translate="0.3 0.2 0.05"/>
  </geometry>
  <execution TimeMax="0.01" TimeOut="0.005"/>
</case>
