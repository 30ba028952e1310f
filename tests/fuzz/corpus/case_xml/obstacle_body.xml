<?xml version="1.0" encoding="UTF-8"?>
<!-- A small 3D dam break with an STL obstacle and an STL body (cases/obstacle_body/README.md).
     Tank 0.5 x 0.25 x 0.3 m, open top; water x in [0, 0.15], full width, 0.15 m deep; a
     hexagonal pier (obstacle.stl, metres) at x = 0.35; a rock (rock.stl, millimetres) on the
     floor at x = 0.21 (scaled 1.5), held fixed by the solver until rigid bodies move. dp = 0.01 m. -->
<case name="obstacle_body" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <geometry dp="0.01" domain_min="-0.05 -0.05 -0.05" domain_max="0.55 0.3 0.4">
    <box role="boundary" min="0 0 0" max="0.5 0.25 0.3" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="0.15 0.25 0.15"/>
    <mesh role="boundary" file="obstacle.stl" units="m" side="inside" layers="3"
          rotate_deg="0 0 30" translate="0.35 0.125 0"/>
    <mesh role="body" name="rock" file="rock.stl" units="mm" material="pine" density="800"
          scale="1.5" rotate_deg="0 0 20" translate="0.21 0.125 0.045"/>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.05"
             ViscoBoundFactor="1" DensityDT="fourtakas" DensityDTvalue="0.1"
             TimeMax="0.5" TimeOut="0.01" RhopOutMin="700" RhopOutMax="1300"/>
</case>
