<mujoco model="fourchamber finger scene">
  <include file="finger.xml"/>
  <include file="../common/visual.xml"/>
  <include file="../common/skybox.xml"/>
  <include file="../common/materials.xml"/>

  <statistic center="0 0 0.05" extent="0.15"/>

  <worldbody>
    <light name="top" pos="0 0 0.6" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0.3 0.3 0.01" material="grid"/>
  </worldbody>
</mujoco>
