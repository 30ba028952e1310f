<?xml version="1.0" encoding="UTF-8"?>
<!-- The 2D dam break of case.xml modelled in 3D: the same column, tank and numerics as a slab
     a = 0.05715 m thick (20 dp at dp = a/20: a periodic axis needs 5 cells of the kernel support
     2h), periodic in y, so that nothing varies across it. It measures what a third dimension costs a scene that is 2D
     (docs/validation.md, "Model no more than the scene needs"). -->
<case name="dambreak2d_slab3d" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <geometry dp="0.00142875" domain_min="-0.05 0 -0.05" domain_max="0.55 0.05715 0.3">
    <box role="boundary" min="0 0 0" max="0.5 0.05715 0.25" open="top front back" layers="3"/>
    <box role="fluid" min="0 0 0" max="0.05715 0.05715 0.1143" hydrostatic="true"/>
  </geometry>
  <periodic x="false" y="true" z="false"/>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.1"
             ViscoBoundFactor="1" DensityDT="fourtakas" DensityDTvalue="0.1"
             TimeMax="0.19" TimeOut="0.002" RhopOutMin="700" RhopOutMax="1300"/>
</case>
