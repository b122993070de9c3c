<mujoco model="bhsba swimmer (bh-sba)">
  <compiler angle="radian"/>

  <option timestep="0.0001" gravity="0 0 0" density="1000" viscosity="0.001" integrator="implicitfast"/>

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
        <general ctrlrange="-0.2417 0.2417"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="bhsba_actuator" rgba="0.85 0.85 0.8 1"/>
    <material name="bhsba_spine" rgba="0.3 0.45 0.75 1"/>
    <material name="bhsba_spring" rgba="0.8 0.2 0.2 1"/>
  </asset>

  <worldbody>
    <body name="head" childclass="bhsba" pos="0 0 0.1">
      <joint name="root" class="main" type="free"/>
      <geom name="head_shell" size="0.03 0.01221 0.01221" pos="-0.0525 0 0" type="ellipsoid" contype="0" conaffinity="0" fluidshape="ellipsoid" mass="0.02513" material="bhsba_spine"/>
      <geom name="head_spine" class="visual" size="0.01125 0.003 0.003" pos="-0.01125 0 0" type="box" mass="0.002" material="bhsba_spine"/>
      <geom name="head_actuator_0" class="visual" size="0.01125 0.007 0.01" pos="-0.01125 0 -0.014" type="box" mass="0.005313" material="bhsba_actuator"/>
      <geom name="head_actuator_1" class="visual" size="0.01125 0.007 0.01" pos="-0.01125 0 0.014" type="box" mass="0.005313" material="bhsba_actuator"/>
      <geom name="head_actuator_fluid" class="visual" size="0.01125 0.0125 0.0125" pos="-0.01125 0 0" type="ellipsoid" group="3" rgba="0.5 0.7 0.9 0.2" fluidshape="ellipsoid" mass="0"/>
      <site name="anchor_head" size="0.001" pos="-0.007499 0 0" group="4"/>
      <site name="centroid" size="0.001" group="4"/>
      <camera name="tracking" pos="0 0 0.45" mode="trackcom"/>
      <body name="tail_link">
        <joint name="spine_hinge" class="spine_hinge"/>
        <geom name="tail_spine" class="visual" size="0.01125 0.003 0.003" pos="0.01125 0 0" type="box" mass="0.002" material="bhsba_spine"/>
        <geom name="tail_actuator_0" class="visual" size="0.01125 0.007 0.01" pos="0.01125 0 -0.014" type="box" mass="0.005313" material="bhsba_actuator"/>
        <geom name="tail_actuator_1" class="visual" size="0.01125 0.007 0.01" pos="0.01125 0 0.014" type="box" mass="0.005313" material="bhsba_actuator"/>
        <geom name="tail_actuator_fluid" class="visual" size="0.01125 0.0125 0.0125" pos="0.01125 0 0" type="ellipsoid" group="3" rgba="0.5 0.7 0.9 0.2" fluidshape="ellipsoid" mass="0"/>
        <site name="anchor_tail" size="0.001" pos="0.007499 0 0" group="4"/>
        <body name="fin_0" pos="0.0225 0 0">
          <joint name="fin_hinge_0" stiffness="0.02778" damping="2.21e-05"/>
          <geom name="fin_0" size="0.005625 0.000125 0.02" pos="0.005625 0 0" type="box" contype="0" conaffinity="0" rgba="0.9 0.9 0.95 0.6" fluidshape="ellipsoid" mass="0.0001553"/>
          <body name="fin_1" pos="0.01125 0 0">
            <joint name="fin_hinge_1" stiffness="0.01389" damping="1.105e-05"/>
            <geom name="fin_1" size="0.005625 0.000125 0.02" pos="0.005625 0 0" type="box" contype="0" conaffinity="0" rgba="0.9 0.9 0.95 0.6" fluidshape="ellipsoid" mass="0.0001553"/>
            <body name="fin_2" pos="0.01125 0 0">
              <joint name="fin_hinge_2" stiffness="0.01389" damping="1.105e-05"/>
              <geom name="fin_2" size="0.005625 0.000125 0.02" pos="0.005625 0 0" type="box" contype="0" conaffinity="0" rgba="0.9 0.9 0.95 0.6" fluidshape="ellipsoid" mass="0.0001553"/>
              <body name="fin_3" pos="0.01125 0 0">
                <joint name="fin_hinge_3" stiffness="0.01389" damping="1.105e-05"/>
                <geom name="fin_3" size="0.005625 0.000125 0.02" pos="0.005625 0 0" type="box" contype="0" conaffinity="0" rgba="0.9 0.9 0.95 0.6" fluidshape="ellipsoid" mass="0.0001553"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="spring" width="0.001" stiffness="1290" springlength="0.008998" material="bhsba_spring">
      <site site="anchor_head"/>
      <site site="anchor_tail"/>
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
    <key name="home" qpos="0 0 0.1 1 0 0 0 -0.9275 0 0 0 0"/>
  </keyframe>
</mujoco>
