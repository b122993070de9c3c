<mujoco model="bhsba swing rig (bh-sba)">
  <compiler angle="radian"/>

  <option timestep="0.0001" integrator="implicitfast"/>

  <size nkey="1"/>

  <default>
    <default class="bhsba">
      <geom friction="0.5" solref="0.002"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2"/>
      </default>
      <default class="collision">
        <geom group="3"/>
      </default>
      <default class="spine_hinge">
        <joint solreflimit="0.002" solimplimit="0.95 0.99" range="-1.047 1.047"/>
      </default>
      <default class="bend">
        <general ctrlrange="-0.2736 0.2736"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="bhsba_actuator" rgba="0.85 0.85 0.8 1"/>
    <material name="bhsba_spine" rgba="0.3 0.45 0.75 1"/>
    <material name="bhsba_spring" rgba="0.8 0.2 0.2 1"/>
  </asset>

  <worldbody>
    <body name="base_link" childclass="bhsba" pos="0 0 0.05">
      <geom name="base_spine" class="visual" size="0.0175 0.003 0.003" pos="-0.0175 0 0" type="box" mass="0" material="bhsba_spine"/>
      <geom name="base_actuator_0" class="visual" size="0.0175 0.007 0.01" pos="-0.0175 0 -0.014" type="box" mass="0" material="bhsba_actuator"/>
      <geom name="base_actuator_1" class="visual" size="0.0175 0.007 0.01" pos="-0.0175 0 0.014" type="box" mass="0" material="bhsba_actuator"/>
      <site name="anchor_base" size="0.001" pos="-0.01167 0 0" group="4"/>
      <camera name="top" pos="0 0 0.25"/>
      <body name="swing_link">
        <joint name="spine_hinge" class="spine_hinge"/>
        <geom name="swing_spine" class="visual" size="0.0175 0.003 0.003" pos="0.0175 0 0" type="box" mass="0.002" material="bhsba_spine"/>
        <geom name="swing_actuator_0" class="visual" size="0.0175 0.007 0.01" pos="0.0175 0 -0.014" type="box" mass="0.008264" material="bhsba_actuator"/>
        <geom name="swing_actuator_1" class="visual" size="0.0175 0.007 0.01" pos="0.0175 0 0.014" type="box" mass="0.008264" material="bhsba_actuator"/>
        <site name="anchor_swing" size="0.001" pos="0.01167 0 0" group="4"/>
        <site name="swing_tip" size="0.001" pos="0.035 0 0" group="4"/>
        <camera name="tracking" target="swing_link" pos="0.05 -0.2 0.2" mode="targetbody"/>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="spring" width="0.001" stiffness="1290" springlength="0.01733" material="bhsba_spring">
      <site site="anchor_base"/>
      <site site="anchor_swing"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="spine_bend" class="bend" joint="spine_hinge"/>
  </actuator>

  <sensor>
    <jointpos joint="spine_hinge" name="jointpos_spine_hinge"/>
    <jointvel joint="spine_hinge" name="jointvel_spine_hinge"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="-0.9558"/>
  </keyframe>
</mujoco>
