<?xml version="1.0" encoding="UTF-8"?>
<case name="tiny" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <geometry dp="0.001" domain_min="-0.01 -0.01 -0.01" domain_max="1.6 1.6 1.6">
    <box role="boundary" min="0 0 0" max="1.58 1.58 1.58" open="top" layers="2"/>
    <box role="fluid" min="0 0 0" max="1.58 1.58 1.58" hydrostatic="true"/>
  </geometry>
  <execution TimeMax="0.002" TimeOut="0.001"/>
</case>
