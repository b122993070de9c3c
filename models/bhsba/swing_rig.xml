<mujoco model="bhsba swing rig (bh-sba)">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0001" integrator="implicitfast"/>
  <default>
    <default class="bhsba">
      <geom friction="0.5 0.005 0.0001" solref="0.002 1" condim="3"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" mass="0"/>
      </default>
      <default class="collision">
        <geom group="3" mass="0"/>
      </default>
      <default class="spine_hinge">
        <joint type="hinge" axis="0 0 1" range="-1.047 1.047" solreflimit="0.002 1" solimplimit="0.95 0.99 0.001"/>
      </default>
      <default class="bend">
        <motor ctrlrange="-0.1344 0.1344"/>
      </default>
    </default>
  </default>
  <asset>
    <material name="bhsba_actuator" rgba=".85 .85 .8 1"/>
    <material name="bhsba_spine" rgba=".3 .45 .75 1"/>
    <material name="bhsba_spring" rgba=".8 .2 .2 1"/>
  </asset>
  <worldbody>
    <body name="base_link" pos="0 0 0.05" childclass="bhsba">
      <geom name="base_spine" class="visual" type="box" size="0.0175 0.003 0.003" pos="-0.0175 0 0" material="bhsba_spine" mass="0"/>
      <geom name="base_actuator_0" class="visual" type="box" size="0.0175 0.007 0.01" pos="-0.0175 0 -0.014" material="bhsba_actuator" mass="0"/>
      <geom name="base_actuator_1" class="visual" type="box" size="0.0175 0.007 0.01" pos="-0.0175 0 0.014" material="bhsba_actuator" mass="0"/>
      <site name="anchor_base" pos="-0.01167 0 0" size="0.001" group="4"/>
      <camera name="top" pos="0 0 0.25" xyaxes="1 0 0 0 1 0"/>
      <body name="swing_link">
        <joint name="spine_hinge" class="spine_hinge"/>
      <geom name="swing_spine" class="visual" type="box" size="0.0175 0.003 0.003" pos="0.0175 0 0" material="bhsba_spine" mass="0.002"/>
      <geom name="swing_actuator_0" class="visual" type="box" size="0.0175 0.007 0.01" pos="0.0175 0 -0.014" material="bhsba_actuator" mass="0.0098"/>
      <geom name="swing_actuator_1" class="visual" type="box" size="0.0175 0.007 0.01" pos="0.0175 0 0.014" material="bhsba_actuator" mass="0.0098"/>
      <site name="anchor_swing" pos="0.01167 0 0" size="0.001" group="4"/>
        <site name="swing_tip" pos="0.035 0 0" size="0.001" group="4"/>
        <camera name="tracking" mode="targetbody" target="swing_link" pos="0.05 -0.2 0.2"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="spring" stiffness="1290" springlength="0.01733"
             width="0.001" material="bhsba_spring">
      <site site="anchor_base"/>
      <site site="anchor_swing"/>
    </spatial>
  </tendon>
  <actuator>
    <motor name="spine_bend" class="bend" joint="spine_hinge"/>
  </actuator>
  <sensor>
    <jointpos name="jointpos_spine_hinge" joint="spine_hinge"/>
    <jointvel name="jointvel_spine_hinge" joint="spine_hinge"/>
  </sensor>
  <keyframe>
    <key name="home" qpos="-0.9558"/>
  </keyframe>
</mujoco>
