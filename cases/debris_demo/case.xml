<?xml version="1.0" encoding="UTF-8"?>
<!-- The default demo (README's main command; cases/debris_demo/README.md): a small dam break in a
     0.6 m flume carries about fifteen granite rocks drawn from a Fuller grading (25-50 mm, procedural
     shapes), placed at random on the floor downstream. dp = 10 mm: about 10,000 particles, a few
     minutes on a 2-core CPU. -->
<case name="debris_demo" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <materials walls="concrete"/>
  <geometry dp="0.01" domain_min="-0.05 -0.05 -0.05" domain_max="0.65 0.17 0.35">
    <box role="boundary" min="0 0 0" max="0.6 0.12 0.2" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="0.15 0.12 0.15" hydrostatic="true"/>
    <debris name="rocks" curve="fuller" d_min="0.025" d_max="0.05" sieves="4" size="sieve"
            volume="0.0012" region_min="0.25 0 0" region_max="0.55 0.12 0.08"
            shapes="procedural" shape_count="6" material="granite" min_size_dp="2.5" seed="11"/>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.05"
             DensityDT="fourtakas" DensityDTvalue="0.1" RigidAlgorithm="dem"
             TimeMax="0.3" TimeOut="0.02"/>
</case>
