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
</materials>
