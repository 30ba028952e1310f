<case name="periodic_void" dimensions="3">
  <constants gravity="0 0 -9.81" speedsound="15" coefh="1.2" cflnumber="0.3" hswl="0.05"/>
  <geometry dp="0.02" domain_min="-0.06 -0.06 -0.06" domain_max="0.16 0.16 0.2">
    <box role="boundary" min="0 0 0" max="0.1 0.1 0.12" open="top,+x" layers="all" side="inside"/>
    <box role="fluid" min="0.02 0.02 0.02" max="0.08 0.08 0.06"/>
    <box role="void" min="0.04 0.04 0.04" max="0.06 0.06 0.06"/>
  </geometry>
  <periodic x="false" y="true" z="false"/>
  <execution StepAlgorithm="verlet" VerletSteps="20" Kernel="cubic" ViscoTreatment="laminar"
             Visco="1e-6" DensityDT="molteni" DensityDTvalue="0.05" TimeMax="0.1" TimeOut="0.01"
             DtIni="1e-4" DtMin="1e-7" GravityRampTime="0.01" MaxLostFraction="0.1"
             DtMinMaxSteps="50" CellDivisions="1"/>
</case>
