<mujoco model="jumper">
  <compiler angle="radian"/>

  <option timestep="1e-05" integrator="implicitfast" cone="elliptic"/>

  <size nkey="1"/>

  <default>
    <default class="jumper">
      <geom friction="0.8" solref="0.0002"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2"/>
      </default>
      <default class="collision">
        <geom group="3"/>
      </default>
      <default class="bar_hinge">
        <joint range="1.311 2.383" armature="5e-09" damping="6.283e-05"/>
      </default>
      <default class="supply_pressure">
        <general ctrlrange="0 200000"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="jumper_silicone" rgba="0.85 0.85 0.8 1"/>
    <material name="jumper_cap" rgba="0.55 0.6 0.65 1"/>
    <material name="jumper_active" rgba="0.9 0.45 0.2 1"/>
  </asset>

  <worldbody>
    <body name="frame" childclass="jumper" pos="0 0 0.00465">
      <inertial pos="0.0004108 0 0.001888" quat="-0.01863 0.7068 0.7069 -0.01862" mass="0.001647" diaginertia="9.59e-08 9.603e-08 1.479e-07"/>
      <joint name="root" class="main" type="free"/>
      <geom name="frame_collision" class="collision" size="0.0116 0.0054" pos="0 0 0.00075" type="cylinder" mass="0"/>
      <geom name="tube" class="visual" size="0.0116 0.00465" type="cylinder" mass="0" material="jumper_silicone"/>
      <geom name="cap" class="visual" size="0.0116 0.00075" pos="0 0 0.0054" type="cylinder" mass="0" material="jumper_cap"/>
      <geom name="part_f" class="visual" size="0.00866 0.00866 0.005" pos="0 0 -0.00465" type="ellipsoid" mass="0" material="jumper_cap"/>
      <site name="centroid" size="0.001" group="4"/>
      <camera name="tracking" quat="0.793 0.6092 0 0" pos="0 -0.3 0.08" mode="trackcom"/>
      <body name="active_bar" pos="-0.00866 0 -0.00415" quat="0.9945 0 0.1045 0">
        <inertial pos="0 0 0.003" mass="0.0001727" diaginertia="5.181e-10 5.181e-10 2.159e-11"/>
        <joint name="bar_hinge" class="bar_hinge" springref="1.833" axis="0 1 0"/>
        <geom name="bar_collision" class="collision" size="0.0005 0.003" pos="0 0 0.003" type="capsule" mass="0"/>
        <geom name="part_b" class="visual" size="0.0005 0.003464 0.003" pos="0 0 0.003" type="box" mass="0" material="jumper_active"/>
        <site name="bar_tip" size="0.0005" pos="0 0 0.006" group="4"/>
      </body>
    </body>
  </worldbody>

  <equality>
    <joint name="latch" joint1="bar_hinge" polycoef="1.361 0 0 0 0" solref="0.0002"/>
  </equality>

  <actuator>
    <general name="supply_pressure" class="supply_pressure" joint="bar_hinge" dyntype="filterexact" dynprm="0.005" gainprm="0"/>
  </actuator>

  <sensor>
    <framepos objtype="site" objname="centroid" name="framepos_centroid"/>
    <framelinvel objtype="site" objname="centroid" name="framelinvel_centroid"/>
    <jointpos joint="bar_hinge" name="jointpos_bar_hinge"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="0 0 0.00465 1 0 0 0 1.361"/>
  </keyframe>
</mujoco>
