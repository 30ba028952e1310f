<?xml version="1.0" encoding="UTF-8"?>
<!-- 2D dam break, Martin & Moyce (1952), aspect n^2 = 2: a water column a = 0.05715 m wide and
     2a high against the left wall of a 0.5 m x 0.25 m open-top tank. dp = a/40 by default; vary it
     with `scree-gencase case.xml OUT --dp VALUE` (the domain leaves room for 3 wall layers down to
     dp = a/5). TimeMax covers T = t sqrt(2 g / a) up to 3.5 (t = 0.19 s). Artificial viscosity 0.1 (the
     usual DualSPHysics dam-break value) and a hydrostatic start. Measured front error at dp = a/40
     (T = 0.84 .. 2.98): +7.1, +10.2, +8.8, +7.3, +4.4, +3.9, +3.0 %: SPH leads the experiment while
     the column starts to move (the experiment's release and no-slip bed slow it), then agrees. -->
<case name="dambreak2d" dimensions="2">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <geometry dp="0.00142875" domain_min="-0.05 0 -0.05" domain_max="0.55 0 0.3">
    <box role="boundary" min="0 0 0" max="0.5 0 0.25" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="0.05715 0 0.1143" hydrostatic="true"/>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.1"
             ViscoBoundFactor="1" DensityDT="fourtakas" DensityDTvalue="0.1"
             TimeMax="0.19" TimeOut="0.002" RhopOutMin="700" RhopOutMax="1300"/>
</case>
