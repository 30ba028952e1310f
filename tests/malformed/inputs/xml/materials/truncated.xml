<materials>
  <property name="pvc">
    <Young_Modulus value="90000000.0"/> <PoissonRatio value="0.23"/>
    <Kfric valu