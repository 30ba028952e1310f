<?xml version="1.0" encoding="UTF-8"?>
<!-- 2D hydrostatic tank: 0.6 m wide, water 0.3 m deep, open top, 3 wall layers. The fluid starts
     at its hydrostatic density and gravity is ramped in over 0.5 s (Adami et al. 2012). After
     settling the interior pressure must match rho g (H - z) within 2 %. No density diffusion:
     with DBC walls the diffusion terms keep a weak circulation going near the walls (max |u| about
     1e-2 m/s at dp = 0.025 with Fourtakas against 8e-4 without, measured at t = 8 s). h = 1.5 dp:
     with h = 2 dp the meniscus at the side walls keeps max |u| near 4e-3 m/s at t = 8 s. With
     h = 1.5 dp max |u| still swings slowly between 1.2e-3 and 2.4e-3 m/s from t = 9 to 12 s
     (measured every 0.1 s; the tolerance 1e-3 sqrt(g H) is 1.7e-3 m/s) and is 1.3e-3 at
     TimeMax = 12 s (69 sqrt(H/g)); the swing comes from the wall particles next to the free
     surface (DBC), which mDBC would remove. -->
<case name="hydrostatic2d" dimensions="2">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="10" hdp="1.5" cflnumber="0.2"/>
  <geometry dp="0.0125" domain_min="-0.1 0 -0.1" domain_max="0.7 0 0.6">
    <box role="boundary" min="0 0 0" max="0.6 0 0.45" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="0.6 0 0.3" hydrostatic="true"/>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.05"
             ViscoBoundFactor="1" DensityDT="none" DensityDTvalue="0.1"
             GravityRampTime="0.5" TimeMax="12" TimeOut="0.1" RhopOutMin="700" RhopOutMax="1300"/>
</case>
