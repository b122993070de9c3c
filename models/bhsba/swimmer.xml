<mujoco model="bhsba swimmer (bh-sba)">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0001" integrator="implicitfast" gravity="0 0 0" density="1000" viscosity="0.001"/>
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
    <body name="head" pos="0 0 0.1" childclass="bhsba">
      <freejoint name="root"/>
      <geom name="head_shell" type="ellipsoid" size="0.03 0.01221 0.01221"
            pos="-0.0525 0 0" mass="0.02118"
            material="bhsba_spine" contype="0" conaffinity="0" fluidshape="ellipsoid"/>
      <geom name="head_spine" class="visual" type="box" size="0.01125 0.003 0.003" pos="-0.01125 0 0" material="bhsba_spine" mass="0.002"/>
      <geom name="head_actuator_0" class="visual" type="box" size="0.01125 0.007 0.01" pos="-0.01125 0 -0.014" material="bhsba_actuator" mass="0.0063"/>
      <geom name="head_actuator_1" class="visual" type="box" size="0.01125 0.007 0.01" pos="-0.01125 0 0.014" material="bhsba_actuator" mass="0.0063"/>
      <site name="anchor_head" pos="-0.007499 0 0" size="0.001" group="4"/>
      <site name="centroid" size="0.001" group="4"/>
      <camera name="tracking" mode="trackcom" pos="0 0 0.45" xyaxes="1 0 0 0 1 0"/>
      <body name="tail_link">
        <joint name="spine_hinge" class="spine_hinge"/>
      <geom name="tail_spine" class="visual" type="box" size="0.01125 0.003 0.003" pos="0.01125 0 0" material="bhsba_spine" mass="0.002"/>
      <geom name="tail_actuator_0" class="visual" type="box" size="0.01125 0.007 0.01" pos="0.01125 0 -0.014" material="bhsba_actuator" mass="0.0063"/>
      <geom name="tail_actuator_1" class="visual" type="box" size="0.01125 0.007 0.01" pos="0.01125 0 0.014" material="bhsba_actuator" mass="0.0063"/>
      <site name="anchor_tail" pos="0.007499 0 0" size="0.001" group="4"/>
        <body name="fin_0" pos="0.0225 0 0">
          <joint name="fin_hinge_0" type="hinge" axis="0 0 1" stiffness="0.02778" damping="2.21e-05"/>
          <geom name="fin_0" type="box" size="0.005625 0.000125 0.02" pos="0.005625 0 0" mass="0.0001553" contype="0" conaffinity="0" rgba=".9 .9 .95 .6" fluidshape="ellipsoid"/>
          <body name="fin_1" pos="0.01125 0 0">
            <joint name="fin_hinge_1" type="hinge" axis="0 0 1" stiffness="0.01389" damping="1.105e-05"/>
            <geom name="fin_1" type="box" size="0.005625 0.000125 0.02" pos="0.005625 0 0" mass="0.0001553" contype="0" conaffinity="0" rgba=".9 .9 .95 .6" fluidshape="ellipsoid"/>
            <body name="fin_2" pos="0.01125 0 0">
              <joint name="fin_hinge_2" type="hinge" axis="0 0 1" stiffness="0.01389" damping="1.105e-05"/>
              <geom name="fin_2" type="box" size="0.005625 0.000125 0.02" pos="0.005625 0 0" mass="0.0001553" contype="0" conaffinity="0" rgba=".9 .9 .95 .6" fluidshape="ellipsoid"/>
              <body name="fin_3" pos="0.01125 0 0">
                <joint name="fin_hinge_3" type="hinge" axis="0 0 1" stiffness="0.01389" damping="1.105e-05"/>
                <geom name="fin_3" type="box" size="0.005625 0.000125 0.02" pos="0.005625 0 0" mass="0.0001553" contype="0" conaffinity="0" rgba=".9 .9 .95 .6" fluidshape="ellipsoid"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="spring" stiffness="1290" springlength="0.008998"
             width="0.001" material="bhsba_spring">
      <site site="anchor_head"/>
      <site site="anchor_tail"/>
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
    <key name="home" qpos="0 0 0.1 1 0 0 0 -0.9275"/>
  </keyframe>
</mujoco>
