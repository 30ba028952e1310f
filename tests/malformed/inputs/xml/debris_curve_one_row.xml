<case name="mesh3d" dimensions="3">
  <geometry dp="0.02" domain_min="-0.1 -0.1 -0.1" domain_max="0.5 0.5 0.5">
    <box role="boundary" min="0 0 0" max="0.4 0.4 0.4" open="top" layers="2"/>
    <box role="fluid" min="0 0 0" max="0.2 0.4 0.1"/>
    <debris name="rocks" curve="curves/one_row.csv" volume="0.0005" region_min="0.05 0.05 0.12" region_max="0.35 0.35 0.3" material="granite" seed="7" min_size_dp="2"/>
  </geometry>
  <execution TimeMax="0.01" TimeOut="0.005"/>
</case>
