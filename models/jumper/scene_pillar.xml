<mujoco model="jumper pillar scene">
  <include file="jumper.xml"/>
  <include file="../common/visual.xml"/>
  <include file="../common/skybox.xml"/>
  <include file="../common/materials.xml"/>

  <statistic center="0.05 0 0.05" extent="0.3"/>

  <worldbody>
    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="1 1 0.05" material="grid"
          friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
    <camera name="side" pos="0.06 -0.5 0.1" xyaxes="1 0 0 0 0.1 1"/>
    <geom name="pillar" type="box" material="prop" friction="0.8 0.005 0.0001" solref="0.0002 1.0"
          size="0.025 0.025 0.065"
          pos="0.105 0 0.065"/>
  </worldbody>
</mujoco>
