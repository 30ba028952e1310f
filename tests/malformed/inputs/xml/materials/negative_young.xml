<materials>
  <property name="pvc">
    <Young_Modulus value="-90000000.0"/> <PoissonRatio value="0.23"/>
    <Kfric value="0.45"/> <Restt value="0.80"/> <Density value="1380"/>
  </property>
</materials>
