<?xml version="1.0" encoding="UTF-8"?>
<case name="tiny" dimensions="2">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <geometry dp="0.01" domain_min="-0.04 0 -0.04" domain_max="0.08 0 0.1">
    <box role="boundary" min="0 0 0" max="0.04 0 0.06" open="top" layers="2"/>
    <mesh role="boundary" file="meshes/cube.stl" units="m" translate="0 0.1 0"/>
    <box role="fluid" min="0 0 0" max="0.02 0 0.03" hydrostatic="true"/>
  </geometry>
  <execution TimeMax="0.002" TimeOut="0.001"/>
</case>
