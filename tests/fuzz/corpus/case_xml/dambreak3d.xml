<?xml version="1.0" encoding="UTF-8"?>
<!-- 3D dam break with an obstacle: SPHERIC validation test 2 (Kleefsman et al. 2005, MARIN).
     Tank 3.22 x 1 x 1 m, open top; water x in [1.992, 3.22], full width, 0.55 m deep; a box
     obstacle x [0.6635, 0.8245], y [0.2955, 0.6985], z [0, 0.161], solid. dp = 0.02 by default
     (about 0.2 M particles); `--dp 0.01` gives about 1.1 M, `--dp 0.004` about 15 M. -->
<case name="dambreak3d" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <geometry dp="0.02" domain_min="-0.15 -0.15 -0.15" domain_max="3.37 1.15 1.5">
    <box role="boundary" min="0 0 0" max="3.22 1 1" open="top" layers="3"/>
    <box role="boundary" min="0.6635 0.2955 0" max="0.8245 0.6985 0.161" side="inside" layers="all"/>
    <box role="fluid" min="1.992 0 0" max="3.22 1 0.55"/>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.01"
             ViscoBoundFactor="1" DensityDT="fourtakas" DensityDTvalue="0.1"
             TimeMax="1.5" TimeOut="0.02" RhopOutMin="700" RhopOutMax="1300"/>
</case>
