<mujoco model="bhsba gripper">
  <compiler angle="radian"/>

  <option timestep="0.0001" integrator="implicitfast"/>

  <size nkey="1"/>

  <default>
    <default class="bhsba">
      <geom friction="0.8" solref="0.002"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2"/>
      </default>
      <default class="collision">
        <geom group="3"/>
      </default>
      <default class="spine_hinge">
        <joint solreflimit="0.002" solimplimit="0.95 0.99" range="-1.484 1.484" axis="0 1 0"/>
      </default>
      <default class="bend">
        <general ctrlrange="-0.2736 0.2736"/>
      </default>
      <default class="lift">
        <general ctrlrange="0 0.1" input="pos" biastype="affine" gainprm="500" biasprm="0 -500"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="bhsba_actuator" rgba="0.85 0.85 0.8 1"/>
    <material name="bhsba_spine" rgba="0.3 0.45 0.75 1"/>
    <material name="bhsba_spring" rgba="0.8 0.2 0.2 1"/>
  </asset>

  <worldbody>
    <body name="palm" childclass="bhsba" pos="0 0 0.0766">
      <joint name="lift" type="slide" damping="20"/>
      <geom name="palm_plate" size="0.05 0.02 0.004" type="box" mass="0.05" material="bhsba_spine"/>
      <camera name="tracking" quat="0.7071 0.7071 0 0" pos="0 -0.35 0" mode="trackcom"/>
      <body name="left_root" pos="0.04 0 -0.035" quat="0.7071 0 0.7071 0">
        <geom name="left_base_spine" class="visual" size="0.0175 0.003 0.003" pos="-0.0175 0 0" type="box" mass="0.002" material="bhsba_spine"/>
        <geom name="left_base_actuator_0" class="visual" size="0.0175 0.01 0.007" pos="-0.0175 -0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
        <geom name="left_base_actuator_1" class="visual" size="0.0175 0.01 0.007" pos="-0.0175 0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
        <site name="anchor_left_base" size="0.001" pos="-0.01167 0 0" group="4"/>
        <body name="left_finger">
          <joint name="left_hinge" class="spine_hinge"/>
          <geom name="left_tip_spine" class="visual" size="0.0175 0.003 0.003" pos="0.0175 0 0" type="box" mass="0.002" material="bhsba_spine"/>
          <geom name="left_tip_actuator_0" class="visual" size="0.0175 0.01 0.007" pos="0.0175 -0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
          <geom name="left_tip_actuator_1" class="visual" size="0.0175 0.01 0.007" pos="0.0175 0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
          <geom name="left_pad" size="0.006 0.01575" pos="0.01925 0 0" quat="0.7071 0 -0.7071 0" type="capsule" mass="0.001"/>
          <site name="anchor_left_tip" size="0.001" pos="0.01167 0 0" group="4"/>
        </body>
      </body>
      <body name="right_root" pos="-0.04 0 -0.035" quat="0.7071 0 0.7071 0">
        <geom name="right_base_spine" class="visual" size="0.0175 0.003 0.003" pos="-0.0175 0 0" type="box" mass="0.002" material="bhsba_spine"/>
        <geom name="right_base_actuator_0" class="visual" size="0.0175 0.01 0.007" pos="-0.0175 -0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
        <geom name="right_base_actuator_1" class="visual" size="0.0175 0.01 0.007" pos="-0.0175 0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
        <site name="anchor_right_base" size="0.001" pos="-0.01167 0 0" group="4"/>
        <body name="right_finger">
          <joint name="right_hinge" class="spine_hinge" axis="0 -1 0"/>
          <geom name="right_tip_spine" class="visual" size="0.0175 0.003 0.003" pos="0.0175 0 0" type="box" mass="0.002" material="bhsba_spine"/>
          <geom name="right_tip_actuator_0" class="visual" size="0.0175 0.01 0.007" pos="0.0175 -0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
          <geom name="right_tip_actuator_1" class="visual" size="0.0175 0.01 0.007" pos="0.0175 0.014 0" type="box" mass="0.008264" material="bhsba_actuator"/>
          <geom name="right_pad" size="0.006 0.01575" pos="0.01925 0 0" quat="0.7071 0 -0.7071 0" type="capsule" mass="0.001"/>
          <site name="anchor_right_tip" size="0.001" pos="0.01167 0 0" group="4"/>
        </body>
      </body>
    </body>
    <body name="object" pos="0 0 0.022">
      <joint name="object_root" type="free"/>
      <geom name="object" size="0.022" friction="0.8" solref="0.002" mass="0.057" material="bhsba_actuator"/>
    </body>
  </worldbody>

  <tendon>
    <spatial name="left_spring" width="0.001" stiffness="9700" springlength="0.02133" material="bhsba_spring">
      <site site="anchor_left_base"/>
      <site site="anchor_left_tip"/>
    </spatial>
    <spatial name="right_spring" width="0.001" stiffness="9700" springlength="0.02133" material="bhsba_spring">
      <site site="anchor_right_base"/>
      <site site="anchor_right_tip"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="left_bend" class="bend" joint="left_hinge"/>
    <general name="right_bend" class="bend" joint="right_hinge"/>
    <general name="lift" class="lift" joint="lift"/>
  </actuator>

  <sensor>
    <framepos objtype="body" objname="object" name="framepos_object"/>
    <jointpos joint="left_hinge" name="jointpos_left_hinge"/>
    <jointpos joint="right_hinge" name="jointpos_right_hinge"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="0 -0.7659 -0.7659 0 0 0.022 1 0 0 0"/>
  </keyframe>
</mujoco>
