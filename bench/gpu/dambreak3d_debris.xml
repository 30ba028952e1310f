<?xml version="1.0" encoding="UTF-8"?>
<!-- Benchmark (bench/gpu/bodies.sh, issue 6): the SPHERIC test 2 dam break of
     cases/dambreak3d/case.xml with about 10,000 procedural granite rocks (Fuller grading,
     16-24 mm sieve size) placed at random on the dry floor between the obstacle and the water.
     At dp = 0.004 about 13 M particles of fluid and walls plus the rocks' particles; run it
     beside cases/dambreak3d/case.xml at the same dp for the bodies' overhead. -->
<case name="dambreak3d_debris" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <materials walls="concrete"/>
  <geometry dp="0.004" domain_min="-0.15 -0.15 -0.15" domain_max="3.37 1.15 1.5">
    <box role="boundary" min="0 0 0" max="3.22 1 1" open="top" layers="3"/>
    <box role="boundary" min="0.6635 0.2955 0" max="0.8245 0.6985 0.161" side="inside" layers="all"/>
    <box role="fluid" min="1.992 0 0" max="3.22 1 0.55"/>
    <debris name="rocks" curve="fuller" d_min="0.016" d_max="0.024" sieves="4" size="sieve"
            volume="0.201" region_min="0.9 0 0" region_max="1.95 1 0.3"
            shapes="procedural" shape_count="16" material="granite" min_size_dp="4" seed="2027"/>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.01"
             ViscoBoundFactor="1" DensityDT="fourtakas" DensityDTvalue="0.1" RigidAlgorithm="dem"
             TimeMax="1.5" TimeOut="0.02" RhopOutMin="700" RhopOutMax="1300"/>
</case>
