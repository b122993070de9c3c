<mujoco model="bhsba gripper">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0001" integrator="implicitfast"/>
  <default>
    <default class="bhsba">
      <geom friction="0.8 0.005 0.0001" solref="0.002 1" condim="3"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" mass="0"/>
      </default>
      <default class="collision">
        <geom group="3" mass="0"/>
      </default>
      <default class="spine_hinge">
        <joint type="hinge" axis="0 1 0" range="-1.484 1.484" solreflimit="0.002 1" solimplimit="0.95 0.99 0.001"/>
      </default>
      <default class="bend">
        <motor ctrlrange="-0.1344 0.1344"/>
      </default>
      <default class="lift">
        <position kp="500" ctrlrange="0 0.1"/>
      </default>
    </default>
  </default>
  <asset>
    <material name="bhsba_actuator" rgba=".85 .85 .8 1"/>
    <material name="bhsba_spine" rgba=".3 .45 .75 1"/>
    <material name="bhsba_spring" rgba=".8 .2 .2 1"/>
  </asset>
  <worldbody>
    <body name="palm" pos="0 0 0.0766" childclass="bhsba">
      <joint name="lift" type="slide" axis="0 0 1" damping="20"/>
      <geom name="palm_plate" type="box" size="0.05 0.02 0.004"
            mass="0.05" material="bhsba_spine"/>
      <camera name="tracking" mode="trackcom" pos="0 -0.35 0" xyaxes="1 0 0 0 0 1"/>
      <body name="left_root" pos="0.04 0 -0.035" quat="0.7071 0 0.7071 0">
      <geom name="left_base_spine" class="visual" type="box" size="0.0175 0.003 0.003" pos="-0.0175 0 0" material="bhsba_spine" mass="0.002"/>
      <geom name="left_base_actuator_0" class="visual" type="box" size="0.0175 0.01 0.007" pos="-0.0175 -0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <geom name="left_base_actuator_1" class="visual" type="box" size="0.0175 0.01 0.007" pos="-0.0175 0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <site name="anchor_left_base" pos="-0.01167 0 0" size="0.001" group="4"/>
        <body name="left_finger">
          <joint name="left_hinge" class="spine_hinge" axis="0 1 0"/>
      <geom name="left_tip_spine" class="visual" type="box" size="0.0175 0.003 0.003" pos="0.0175 0 0" material="bhsba_spine" mass="0.002"/>
      <geom name="left_tip_actuator_0" class="visual" type="box" size="0.0175 0.01 0.007" pos="0.0175 -0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <geom name="left_tip_actuator_1" class="visual" type="box" size="0.0175 0.01 0.007" pos="0.0175 0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <site name="anchor_left_tip" pos="0.01167 0 0" size="0.001" group="4"/>
          <geom name="left_pad" type="capsule" size="0.006"
                fromto="0.0035 0 0 0.035 0 0" mass="0.001"/>
        </body>
      </body>
      <body name="right_root" pos="-0.04 0 -0.035" quat="0.7071 0 0.7071 0">
      <geom name="right_base_spine" class="visual" type="box" size="0.0175 0.003 0.003" pos="-0.0175 0 0" material="bhsba_spine" mass="0.002"/>
      <geom name="right_base_actuator_0" class="visual" type="box" size="0.0175 0.01 0.007" pos="-0.0175 -0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <geom name="right_base_actuator_1" class="visual" type="box" size="0.0175 0.01 0.007" pos="-0.0175 0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <site name="anchor_right_base" pos="-0.01167 0 0" size="0.001" group="4"/>
        <body name="right_finger">
          <joint name="right_hinge" class="spine_hinge" axis="0 -1 0"/>
      <geom name="right_tip_spine" class="visual" type="box" size="0.0175 0.003 0.003" pos="0.0175 0 0" material="bhsba_spine" mass="0.002"/>
      <geom name="right_tip_actuator_0" class="visual" type="box" size="0.0175 0.01 0.007" pos="0.0175 -0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <geom name="right_tip_actuator_1" class="visual" type="box" size="0.0175 0.01 0.007" pos="0.0175 0.014 0" material="bhsba_actuator" mass="0.0098"/>
      <site name="anchor_right_tip" pos="0.01167 0 0" size="0.001" group="4"/>
          <geom name="right_pad" type="capsule" size="0.006"
                fromto="0.0035 0 0 0.035 0 0" mass="0.001"/>
        </body>
      </body>
    </body>
    <body name="object" pos="0 0 0.022">
      <freejoint name="object_root"/>
      <geom name="object" type="sphere" size="0.022" mass="0.057"
            friction="0.8 0.005 0.0001" material="bhsba_actuator"/>
    </body>
  </worldbody>
  <tendon>
    <spatial name="left_spring" stiffness="9700" springlength="0.02133" width="0.001" material="bhsba_spring">
      <site site="anchor_left_base"/>
      <site site="anchor_left_tip"/>
    </spatial>
    <spatial name="right_spring" stiffness="9700" springlength="0.02133" width="0.001" material="bhsba_spring">
      <site site="anchor_right_base"/>
      <site site="anchor_right_tip"/>
    </spatial>
  </tendon>
  <actuator>
    <motor name="left_bend" class="bend" joint="left_hinge"/>
    <motor name="right_bend" class="bend" joint="right_hinge"/>
    <position name="lift" class="lift" joint="lift"/>
  </actuator>
  <sensor>
    <framepos name="framepos_object" objtype="body" objname="object"/>
    <jointpos name="jointpos_left_hinge" joint="left_hinge"/>
    <jointpos name="jointpos_right_hinge" joint="right_hinge"/>
  </sensor>
  <keyframe>
    <key name="home" qpos="0 -0.7659 -0.7659 0 0 0.022 1 0 0 0"/>
  </keyframe>
</mujoco>
