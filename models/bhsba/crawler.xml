<mujoco model="bhsba crawler (bh-sba)">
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
        <joint type="hinge" axis="0 1 0" range="-1.047 1.047" solreflimit="0.002 1" solimplimit="0.95 0.99 0.001"/>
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
    <body name="rear_link" pos="0 0 0.03354" quat="0.9716 0 0.2367 0" childclass="bhsba">
      <freejoint name="root"/>
      <geom name="rear_spine" class="visual" type="box" size="0.0175 0.003 0.003" pos="-0.0175 0 0" material="bhsba_spine" mass="0.002"/>
      <geom name="rear_actuator_0" class="visual" type="box" size="0.0175 0.01 0.007" pos="-0.0175 -0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <geom name="rear_actuator_0_collision" class="collision" type="box" size="0.0175 0.01 0.007" pos="-0.0175 -0.014 0"/>
      <geom name="rear_actuator_1" class="visual" type="box" size="0.0175 0.01 0.007" pos="-0.0175 0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <geom name="rear_actuator_1_collision" class="collision" type="box" size="0.0175 0.01 0.007" pos="-0.0175 0.014 0"/>
      <geom name="rear_leg_left" type="capsule" size="0.002" fromto="-0.035 0.028 0 -0.04355 0.028 -0.02349" mass="0.00045" material="bhsba_spine"/>
      <geom name="rear_leg_right" type="capsule" size="0.002" fromto="-0.035 -0.028 0 -0.04355 -0.028 -0.02349" mass="0.00045" material="bhsba_spine"/>
      <geom name="rear_bar" class="visual" type="capsule" size="0.002" fromto="-0.035 -0.028 0 -0.035 0.028 0" material="bhsba_spine"/>
      <site name="anchor_rear" pos="-0.01167 0 0" size="0.001" group="4"/>
      <site name="centroid" size="0.001" group="4"/>
      <camera name="tracking" mode="trackcom" pos="0.05 -0.35 0.12" xyaxes="1 0 0 0 0.33 1"/>
      <body name="front_link">
        <joint name="spine_hinge" class="spine_hinge"/>
      <geom name="front_spine" class="visual" type="box" size="0.0175 0.003 0.003" pos="0.0175 0 0" material="bhsba_spine" mass="0.002"/>
      <geom name="front_actuator_0" class="visual" type="box" size="0.0175 0.01 0.007" pos="0.0175 -0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <geom name="front_actuator_0_collision" class="collision" type="box" size="0.0175 0.01 0.007" pos="0.0175 -0.014 0"/>
      <geom name="front_actuator_1" class="visual" type="box" size="0.0175 0.01 0.007" pos="0.0175 0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <geom name="front_actuator_1_collision" class="collision" type="box" size="0.0175 0.01 0.007" pos="0.0175 0.014 0"/>
      <geom name="front_leg_left" type="capsule" size="0.002" fromto="0.035 0.028 0 0.02645 0.028 -0.02349" mass="0.00045" material="bhsba_spine"/>
      <geom name="front_leg_right" type="capsule" size="0.002" fromto="0.035 -0.028 0 0.02645 -0.028 -0.02349" mass="0.00045" material="bhsba_spine"/>
      <geom name="front_bar" class="visual" type="capsule" size="0.002" fromto="0.035 -0.028 0 0.035 0.028 0" material="bhsba_spine"/>
      <site name="anchor_front" pos="0.01167 0 0" size="0.001" group="4"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="spring" stiffness="1290" springlength="0.01733"
             width="0.001" material="bhsba_spring">
      <site site="anchor_rear"/>
      <site site="anchor_front"/>
    </spatial>
  </tendon>
  <actuator>
    <motor name="spine_bend" class="bend" joint="spine_hinge"/>
  </actuator>
  <sensor>
    <framepos name="framepos_centroid" objtype="site" objname="centroid"/>
    <framelinvel name="framelinvel_centroid" objtype="site" objname="centroid"/>
    <jointpos name="jointpos_spine_hinge" joint="spine_hinge"/>
  </sensor>
  <keyframe>
    <key name="home" qpos="0 0 0.03354 0.9716 0 0.2367 0 -0.9558"/>
  </keyframe>
</mujoco>
