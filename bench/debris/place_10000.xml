<?xml version="1.0" encoding="UTF-8"?>
<!-- Benchmark (bench/debris/place_10000.sh): about 10,000 procedural granite rocks of 20-60 mm
     (sieve size) placed without overlap in a 1.2 x 1.2 x 0.5 m region of an open tank, dp = 5 mm
     (4 dp and more per rock). A thin water layer only because a case needs fluid. -->
<case name="place_10000" dimensions="3">
  <materials walls="concrete"/>
  <geometry dp="0.005" domain_min="-0.02 -0.02 -0.02" domain_max="1.42 1.22 0.62">
    <box role="boundary" min="0 0 0" max="1.4 1.2 0.6" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="0.2 1.2 0.05"/>
    <debris curve="place_10000_curve.csv" size="sieve" volume="0.14"
            region_min="0.2 0 0" region_max="1.4 1.2 0.5" shapes="procedural" shape_count="16"
            material="granite" min_size_dp="4" seed="2026"/>
  </geometry>
  <execution TimeMax="1" TimeOut="0.1"/>
</case>
