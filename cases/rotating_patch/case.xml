<?xml version="1.0" encoding="UTF-8"?>
<!-- Rotating square patch (Colagrossi 2005; Le Touzé, Colagrossi, Colicchio & Greco 2013): a free
     square of fluid, side L = 1, rho = 1, centred at (0.5, 0.5) in the x-z plane, starts in rigid
     rotation at omega = 1 (u = omega (z - 0.5), w = -omega (x - 0.5): clockwise seen with x right and z up) with
     the pressure of the inviscid solution (a double sine series, p = 0 on the free surface and
     -0.1473 rho omega^2 L^2 at the centre). No walls, no gravity. c0 = 5 sqrt(2) = 10 times the
     largest initial speed omega L / sqrt(2). Negative pressure under a free surface: the test of
     the tensile instability. README.md has the choices and what they give. -->
<case name="rotating_patch" dimensions="2">
  <constants gravity="0 0 0" rhop0="1" gamma="7" speedsound="7.0710678" hdp="2" cflnumber="0.2"/>
  <geometry dp="0.02" domain_min="-5 0 -5" domain_max="6 0 6">
    <box role="fluid" min="0 0 0" max="1 0 1">
      <velocity x="z-0.5" z="-(x-0.5)"/>
      <pressure field="rotating_square_patch" side="1" omega="1" centre_x="0.5" centre_z="0.5"/>
    </box>
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.02"
             DensityDT="molteni" DensityDTvalue="0.1" TimeMax="8" TimeOut="0.1"
             RhopOutMin="0.5" RhopOutMax="1.5"/>
</case>
