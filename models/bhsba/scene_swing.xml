<mujoco model="bhsba swing scene">
  <include file="swing_rig.xml"/>
  <include file="../common/visual.xml"/>
  <include file="../common/skybox.xml"/>
  <include file="../common/materials.xml"/>

  <statistic center="0 0 0.05" extent="0.3"/>

  <worldbody>
    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>
    <camera name="side" pos="0 -0.4 0.1" xyaxes="1 0 0 0 0.2 1"/>
  </worldbody>
</mujoco>
