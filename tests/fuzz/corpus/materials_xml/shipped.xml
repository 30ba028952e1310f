<?xml version="1.0" encoding="UTF-8"?>
<!-- Scree's shipped materials library, in the seed's format (gencase/materials_xml.hpp documents
     every element). A case uses it when its <materials> element names no file of its own.

     Units: Young_Modulus Pa, Density kg/m3; PoissonRatio, Restt (normal restitution), Kfric
     (kinetic friction) and Sfric (static friction; Kfric when omitted) are dimensionless.

     Sources (cited per value below):
     [seed]  the seed's SPH-DCDEM validation table (DESIGN.md; ../shared/reference/dem/
             hertz_normal_impact.md): steel 200e9 / 0.30 / e 0.85, aluminium 65e9 / 0.33 / 0.75,
             lead 16e9 / 0.42 / 0.40.
     [DSPH]  DualSPHysics Floating_Materials.xml, as quoted in hertz_normal_impact.md.
     [CO]    Chung & Ooi (2011), "Benchmark tests for verifying discrete element modelling codes
             at particle impact level", Granular Matter 13:643-656, test inputs (glass, limestone).
     [WH]    USDA Forest Products Laboratory, Wood Handbook, FPL-GTR-190 (2010), tables 5-3a
             (moduli along the grain, 12 % moisture) and 4-3 / 5-1 (specific gravity).
     [ET]    common engineering handbook values (e.g. The Engineering ToolBox, "Young's
             modulus", "Densities of solids", "Friction coefficients"), rounded.
     Values without a measured source are marked "assumed"; restitution and friction of rock and
     wood depend on surface state and are best calibrated for a given study. -->
<materials>
  <property name="steel">
    <Young_Modulus value="200e9"/>   <!-- [seed] -->
    <PoissonRatio value="0.30"/>     <!-- [seed] -->
    <Restt value="0.85"/>            <!-- [seed] -->
    <Kfric value="0.45"/>            <!-- [DSPH] -->
    <Density value="7850"/>          <!-- [ET], carbon steel -->
  </property>
  <property name="aluminium">
    <Young_Modulus value="65e9"/>    <!-- [seed] -->
    <PoissonRatio value="0.33"/>     <!-- [seed] -->
    <Restt value="0.75"/>            <!-- [seed] -->
    <Kfric value="0.65"/>            <!-- [DSPH] -->
    <Density value="2700"/>          <!-- [ET] -->
  </property>
  <property name="lead">
    <Young_Modulus value="16e9"/>    <!-- [seed] -->
    <PoissonRatio value="0.42"/>     <!-- [seed] -->
    <Restt value="0.40"/>            <!-- [seed] -->
    <Kfric value="0.50"/>            <!-- assumed (lead on steel is about 0.5 [ET]) -->
    <Density value="11340"/>         <!-- [ET] -->
  </property>
  <property name="pvc">
    <Young_Modulus value="3e9"/>     <!-- [DSPH] -->
    <PoissonRatio value="0.30"/>     <!-- [DSPH] -->
    <Restt value="0.60"/>            <!-- [DSPH] -->
    <Kfric value="0.45"/>            <!-- [DSPH] -->
    <Density value="1380"/>          <!-- [ET], rigid PVC -->
  </property>
  <property name="glass">
    <Young_Modulus value="65e9"/>    <!-- [DSPH] ([CO] uses 48e9 / 0.20 for its glass beads) -->
    <PoissonRatio value="0.23"/>     <!-- [DSPH] -->
    <Restt value="0.85"/>            <!-- [DSPH] -->
    <Kfric value="0.40"/>            <!-- [DSPH] -->
    <Density value="2500"/>          <!-- [ET], soda-lime glass ([CO]: 2800) -->
  </property>
  <property name="limestone">
    <Young_Modulus value="20e9"/>    <!-- [CO] ([DSPH] uses a softer 8e9) -->
    <PoissonRatio value="0.25"/>     <!-- [CO] -->
    <Restt value="0.45"/>            <!-- [DSPH] -->
    <Kfric value="0.35"/>            <!-- [DSPH] -->
    <Density value="2500"/>          <!-- [CO] -->
  </property>
  <property name="granite">
    <Young_Modulus value="50e9"/>    <!-- [ET], granite 40-70 GPa -->
    <PoissonRatio value="0.25"/>     <!-- [ET] -->
    <Restt value="0.80"/>            <!-- assumed, hard rock on hard rock -->
    <Kfric value="0.60"/>            <!-- Byerlee (1978), "Friction of rocks", Pure Appl.
                                          Geophys. 116:615: mu about 0.6 to 0.85 for most rocks -->
    <Sfric value="0.70"/>            <!-- assumed, within Byerlee's range -->
    <Density value="2650"/>          <!-- [ET] -->
  </property>
  <property name="concrete">
    <Young_Modulus value="30e9"/>    <!-- [ET], normal-strength concrete -->
    <PoissonRatio value="0.20"/>     <!-- [ET] -->
    <Restt value="0.60"/>            <!-- assumed -->
    <Kfric value="0.60"/>            <!-- [ET], concrete on rock / concrete, dry -->
    <Density value="2400"/>          <!-- [ET] -->
  </property>
  <property name="hardwood">
    <Young_Modulus value="12e9"/>    <!-- [WH], white oak along the grain 12.3 GPa ([DSPH]
                                          uses 2e8, far softer than real wood) -->
    <PoissonRatio value="0.20"/>     <!-- [DSPH] -->
    <Restt value="0.60"/>            <!-- [DSPH] -->
    <Kfric value="0.70"/>            <!-- [DSPH] -->
    <Density value="750"/>           <!-- [WH], white oak, 12 % moisture -->
  </property>
  <property name="softwood">
    <Young_Modulus value="10e9"/>    <!-- [WH], spruce / fir along the grain 9-11 GPa ([DSPH]
                                          uses 7e7) -->
    <PoissonRatio value="0.10"/>     <!-- [DSPH] -->
    <Restt value="0.50"/>            <!-- [DSPH] -->
    <Kfric value="0.75"/>            <!-- [DSPH] -->
    <Density value="450"/>           <!-- [WH], spruce, 12 % moisture -->
  </property>
  <property name="pine">
    <Young_Modulus value="12e9"/>    <!-- [WH], loblolly pine along the grain 12.3 GPa -->
    <PoissonRatio value="0.10"/>     <!-- as softwood [DSPH] -->
    <Restt value="0.50"/>            <!-- as softwood [DSPH] -->
    <Kfric value="0.75"/>            <!-- as softwood [DSPH] -->
    <Density value="550"/>           <!-- [WH], loblolly pine, 12 % moisture -->
  </property>
  <!-- A pair overrides the solver's combination rule for two materials, e.g.
  <pair a="granite" b="concrete"> <Restt value="0.7"/> <Kfric value="0.6"/> </pair>
       (none shipped: no measured values at hand). -->
</materials>
