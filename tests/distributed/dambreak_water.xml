<?xml version="1.0" encoding="UTF-8"?>
<!-- The overlap test of tests/distributed (docs/distributed.md, "Overlap"): the tank and water of
     dambreak_bodies.xml without the cubes, so that every step's exchange travels while the second
     pass runs. Tank 0.9 x 0.2 x 0.3 m, water x in [0, 0.5], 0.2 m deep; dp = 0.02 m. -->
<case name="distributed_dambreak_water" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <geometry dp="0.02" domain_min="-0.1 -0.1 -0.1" domain_max="1.0 0.3 0.4">
    <box role="boundary" min="0 0 0" max="0.9 0.2 0.3" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="0.5 0.2 0.2" hydrostatic="true"/>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.05"
             DensityDT="fourtakas" DensityDTvalue="0.1"
             TimeMax="0.3" TimeOut="0.05" RhopOutMin="700" RhopOutMax="1300"/>
</case>
