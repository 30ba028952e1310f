<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by make_case.py (cases/cubes_dambreak/README.md): 1 cube(s) of 0.15 m, shells of 2 layers,
     density 800, front face 1.7 m downstream of the gate at x = 1.0 m; 0.40 m of water
     behind it; flume 5.0 m long, 0.7 m wide; dp = 0.02 m. -->
<case name="cubes_dambreak_shell" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <materials walls="pvc"/>
  <geometry dp="0.02" domain_min="-0.2 -0.2 -0.2" domain_max="5.2 0.9 0.9">
    <box role="boundary" min="0 0 0" max="5.0 0.7 0.7" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="1.0 0.7 0.4" hydrostatic="true"/>
    <mesh role="body" name="cube0" file="cube.stl" units="m" material="pine" density="800" fill="shell" layers="2"
          translate="2.7000 0.2750 0.0000"/>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.05"
             DensityDT="fourtakas" DensityDTvalue="0.1" RigidAlgorithm="dem"
             TimeMax="1.5" TimeOut="0.02" RhopOutMin="700" RhopOutMax="1300"/>
</case>
