<mujoco model="bhsba crawler (bh-sba)">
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
        <joint solreflimit="0.002" solimplimit="0.95 0.99" range="-1.047 1.047" axis="0 1 0"/>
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
    <body name="rear_link" childclass="bhsba" pos="0 0 0.04419" quat="0.9716 0 0.2367 0">
      <joint name="root" class="main" type="free"/>
      <geom name="rear_spine" class="visual" size="0.0175 0.003 0.003" pos="-0.0175 0 0" type="box" mass="0.002" material="bhsba_spine"/>
      <geom name="rear_actuator_0" class="visual" size="0.0175 0.01 0.007" pos="-0.0175 -0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
      <geom name="rear_actuator_0_collision" class="collision" size="0.0175 0.01 0.007" pos="-0.0175 -0.014 0" type="box" mass="0"/>
      <geom name="rear_actuator_1" class="visual" size="0.0175 0.01 0.007" pos="-0.0175 0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
      <geom name="rear_actuator_1_collision" class="collision" size="0.0175 0.01 0.007" pos="-0.0175 0.014 0" type="box" mass="0"/>
      <geom name="rear_leg_left" size="0.002 0.01707" pos="-0.035 0.028 -0.01707" type="capsule" friction="0.3421" mass="0.001986" material="bhsba_spine"/>
      <geom name="rear_leg_right" size="0.002 0.01707" pos="-0.035 -0.028 -0.01707" type="capsule" friction="0.3421" mass="0.001986" material="bhsba_spine"/>
      <geom name="rear_bar" class="visual" size="0.002 0.028" pos="-0.035 0 0" quat="0.7071 0.7071 0 0" type="capsule" mass="0" material="bhsba_spine"/>
      <site name="anchor_rear" size="0.001" pos="-0.01167 0 0" group="4"/>
      <site name="centroid" size="0.001" group="4"/>
      <camera name="tracking" quat="0.8104 0.5859 0 0" pos="0.05 -0.35 0.12" mode="trackcom"/>
      <body name="front_link">
        <joint name="spine_hinge" class="spine_hinge"/>
        <geom name="front_spine" class="visual" size="0.0175 0.003 0.003" pos="0.0175 0 0" type="box" mass="0.002" material="bhsba_spine"/>
        <geom name="front_actuator_0" class="visual" size="0.0175 0.01 0.007" pos="0.0175 -0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
        <geom name="front_actuator_0_collision" class="collision" size="0.0175 0.01 0.007" pos="0.0175 -0.014 0" type="box" mass="0"/>
        <geom name="front_actuator_1" class="visual" size="0.0175 0.01 0.007" pos="0.0175 0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
        <geom name="front_actuator_1_collision" class="collision" size="0.0175 0.01 0.007" pos="0.0175 0.014 0" type="box" mass="0"/>
        <geom name="front_leg_left" size="0.002 0.01707" pos="0.035 0.028 -0.01707" type="capsule" friction="0.3421" mass="0.001986" material="bhsba_spine"/>
        <geom name="front_leg_right" size="0.002 0.01707" pos="0.035 -0.028 -0.01707" type="capsule" friction="0.3421" mass="0.001986" material="bhsba_spine"/>
        <geom name="front_bar" class="visual" size="0.002 0.028" pos="0.035 0 0" quat="0.7071 0.7071 0 0" type="capsule" mass="0" material="bhsba_spine"/>
        <site name="anchor_front" size="0.001" pos="0.01167 0 0" group="4"/>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="spring" width="0.001" stiffness="1290" springlength="0.01733" material="bhsba_spring">
      <site site="anchor_rear"/>
      <site site="anchor_front"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="spine_bend" class="bend" joint="spine_hinge"/>
  </actuator>

  <sensor>
    <framepos objtype="site" objname="centroid" name="framepos_centroid"/>
    <framelinvel objtype="site" objname="centroid" name="framelinvel_centroid"/>
    <jointpos joint="spine_hinge" name="jointpos_spine_hinge"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="0 0 0.04419 0.9716 0 0.2367 0 -0.9558"/>
  </keyframe>
</mujoco>
