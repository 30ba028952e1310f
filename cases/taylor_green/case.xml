<?xml version="1.0" encoding="UTF-8"?>
<!-- Taylor-Green vortex (Taylor & Green 1937), Re = U L / nu = 100: a periodic unit square in x
     and z (no walls, no gravity), U = 1, rho = 1, c0 = 10 U, laminar viscosity nu = U L / Re.
     Initial field (x-z plane): u = -U cos(2 pi x) sin(2 pi z), w = U sin(2 pi x) cos(2 pi z) and
     the pressure of the steady Euler balance p = -(rho U^2 / 4) (cos(4 pi x) + cos(4 pi z)).
     The kinetic energy decays as KE/KE0 = e^(2bt), b = -8 pi^2 / Re. README.md has the choices
     and what they give. -->
<case name="taylor_green" dimensions="2">
  <constants gravity="0 0 0" rhop0="1" gamma="7" speedsound="10" hdp="2" cflnumber="0.2"/>
  <geometry dp="0.02" domain_min="0 0 0" domain_max="1 0 1">
    <box role="fluid" min="0 0 0" max="1 0 1">
      <velocity x="-cos(2*pi*x)*sin(2*pi*z)" z="sin(2*pi*x)*cos(2*pi*z)"/>
      <pressure value="-0.25*rhop0*(cos(4*pi*x)+cos(4*pi*z))"/>
    </box>
  </geometry>
  <periodic x="true" z="true"/>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="laminar" Visco="0.01"
             DensityDT="molteni" DensityDTvalue="0.1" Shifting="full" ShiftCoef="-30"
             TimeMax="2" TimeOut="0.05"
             RhopOutMin="0.5" RhopOutMax="1.5"/>
</case>
