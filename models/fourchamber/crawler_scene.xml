<mujoco model="crawler scene">
  <include file="crawler.xml"/>
  <include file="../common/visual.xml"/>
  <include file="../common/skybox.xml"/>
  <include file="../common/materials.xml"/>

  <statistic center="0 0 0.02" extent="0.25"/>

  <worldbody>
    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.05" material="grid" contype="1"
          conaffinity="2" friction="0.02688 0.005 0.0001"
          solref="0.002 1"/>
    <camera name="side" pos="0.1 -0.45 0.12" xyaxes="1 0 0 0 0.26 0.97"/>
  </worldbody>
</mujoco>
