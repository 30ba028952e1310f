<?xml version="1.0" encoding="UTF-8"?>
<!-- The rank-count test of tests/distributed (docs/distributed.md): a small 3D dam break with
     three cubes (cases/cubes_dambreak/cube.stl scaled to 0.08 m) in the water column, where the
     slabs of 2 and 3 ranks are cut: two pine cubes 0.06 m above the floor that the water carries
     across the cuts, and a granite one resting on the floor across the cut of 2 ranks (its wall
     contacts span two slabs). Tank 0.9 x 0.2 x 0.3 m, water x in [0, 0.5], 0.2 m deep; cubes
     from x = 0.1, 0.26 and 0.34 m; dp = 0.02 m. -->
<case name="distributed_dambreak_bodies" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <materials walls="pvc"/>
  <geometry dp="0.02" domain_min="-0.1 -0.1 -0.1" domain_max="1.0 0.3 0.4">
    <box role="boundary" min="0 0 0" max="0.9 0.2 0.3" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="0.5 0.2 0.2" hydrostatic="true"/>
    <mesh role="body" name="cube0" file="../../cases/cubes_dambreak/cube.stl" units="m"
          material="pine" density="800" scale="0.5333" translate="0.1 0.06 0.06"/>
    <mesh role="body" name="cube1" file="../../cases/cubes_dambreak/cube.stl" units="m"
          material="granite" density="2650" scale="0.5333" translate="0.26 0.06 0.0"/>
    <mesh role="body" name="cube2" file="../../cases/cubes_dambreak/cube.stl" units="m"
          material="pine" density="800" scale="0.5333" translate="0.34 0.06 0.06"/>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.05"
             DensityDT="fourtakas" DensityDTvalue="0.1" RigidAlgorithm="dem"
             TimeMax="0.3" TimeOut="0.05" RhopOutMin="700" RhopOutMax="1300"/>
</case>
