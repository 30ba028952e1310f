<?xml version="1.0" encoding="UTF-8"?>
<!-- cases/debrisflow/case.xml with every rock a shell of 4 particle layers (2h/dp, the kernel
     support: what the fluid sees of a body), for validation.json's solid vs shell comparison.
     A small debris flow (cases/debrisflow/README.md): a dam-break wave in a 1.2 m flume hits a
     field of granite rocks drawn from a Rosin-Rammler grading (d63 = 60 mm, n = 3, 40-90 mm),
     placed at random orientations without overlap on the floor downstream of the gate.
     dp = 10 mm: a few tens of thousands of particles, so it builds in seconds and runs on a
     2-core CPU in minutes once the solver moves bodies (issue 6; until then they are held). -->
<case name="debrisflow_shell" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <materials walls="concrete"/>  <!-- the shipped materials/materials.xml -->
  <geometry dp="0.01" domain_min="-0.05 -0.05 -0.05" domain_max="1.25 0.25 0.45">
    <box role="boundary" min="0 0 0" max="1.2 0.2 0.35" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="0.3 0.2 0.25"/>
    <debris name="rocks" curve="rosin_rammler" d63="0.06" exponent="3" d_min="0.04" d_max="0.09"
            sieves="6" size="sieve" volume="0.004"
            region_min="0.5 0 0" region_max="1.1 0.2 0.2"
            shapes="procedural" shape_count="8" material="granite" min_size_dp="4" seed="5"
            fill="shell" layers="4"/>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.05"
             DensityDT="fourtakas" DensityDTvalue="0.1" TimeMax="0.5" TimeOut="0.02"/>
</case>
