<mujoco model="fourchamber gripper">
  <compiler angle="radian"/>

  <option timestep="0.001" integrator="implicitfast" cone="elliptic" noslip_iterations="5"/>

  <size nkey="1"/>

  <asset>
    <material name="fourchamber_silicone" rgba="0.85 0.85 0.8 1"/>
    <material name="fourchamber_silicone_dark" rgba="0.55 0.6 0.65 1"/>
    <material name="fourchamber_tip" rgba="0.9 0.45 0.2 1"/>
    <material name="fourchamber_table" rgba="0.3 0.35 0.4 1"/>
    <material name="fourchamber_prop" rgba="0.8 0.75 0.3 1"/>
    <material name="fourchamber_glass" rgba="0.6 0.8 0.9 0.5"/>
    <material name="fourchamber_metal" rgba="0.7 0.7 0.72 1"/>
    <material name="target" rgba="0.2 0.8 0.3 0.5"/>
    <material name="target_default" rgba="0.2 0.8 0.3 0.5"/>
    <material name="target_highlight" rgba="0.1 1 0.2 0.8"/>
    <material name="self" rgba="0.7 0.5 0.3 1"/>
    <material name="self_default" rgba="0.7 0.5 0.3 1"/>
    <material name="self_highlight" rgba="0 0.5 0.3 1"/>
    <material name="effector" rgba="0.7 0.4 0.2 1"/>
    <material name="effector_default" rgba="0.7 0.4 0.2 1"/>
    <material name="effector_highlight" rgba="0 0.5 0.3 1"/>
  </asset>

  <worldbody>
    <geom name="table" size="0.5 0.5 0.01" type="plane" friction="0.8" material="fourchamber_table"/>
    <camera name="side" quat="0.8023 0.5969 0 0" pos="0 -0.35 0.12"/>
    <camera name="tracking" target="palm" pos="0.18 -0.18 0.2" mode="targetbodycom"/>
    <light name="top" pos="0 0 1" type="directional"/>
    <body name="palm" pos="0 0 0.136">
      <joint name="palm_lift" type="slide" range="-0.05 0.15" damping="32.57"/>
      <geom name="palm_plate" size="0.056 0.004" pos="0 0 0.004" type="cylinder" contype="2" mass="0.06" material="self"/>
      <body name="finger0_base" pos="0 0.044 0" quat="0 1 0 0">
        <geom name="finger0_connector" size="0.008 0.008 0.00325" pos="0 0 0.00325" type="box" contype="2" mass="0.00178" material="fourchamber_silicone_dark"/>
        <body name="finger0_unit_0" pos="0 0 0.00975">
          <joint name="finger0_bend_x_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="1 0 0"/>
          <joint name="finger0_bend_y_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="0 1 0"/>
          <geom name="finger0_unit_geom_0" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
          <body name="finger0_unit_1" pos="0 0 0.0065">
            <joint name="finger0_bend_x_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="1 0 0"/>
            <joint name="finger0_bend_y_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="0 1 0"/>
            <geom name="finger0_unit_geom_1" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
            <body name="finger0_unit_2" pos="0 0 0.0065">
              <joint name="finger0_bend_x_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="1 0 0"/>
              <joint name="finger0_bend_y_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="0 1 0"/>
              <geom name="finger0_unit_geom_2" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
              <body name="finger0_unit_3" pos="0 0 0.0065">
                <joint name="finger0_bend_x_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="1 0 0"/>
                <joint name="finger0_bend_y_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="0 1 0"/>
                <geom name="finger0_unit_geom_3" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                <body name="finger0_unit_4" pos="0 0 0.0065">
                  <joint name="finger0_bend_x_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="1 0 0"/>
                  <joint name="finger0_bend_y_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="0 1 0"/>
                  <geom name="finger0_unit_geom_4" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                  <body name="finger0_unit_5" pos="0 0 0.0065">
                    <joint name="finger0_bend_x_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="1 0 0"/>
                    <joint name="finger0_bend_y_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="0 1 0"/>
                    <geom name="finger0_unit_geom_5" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                    <body name="finger0_unit_6" pos="0 0 0.0065">
                      <joint name="finger0_bend_x_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="1 0 0"/>
                      <joint name="finger0_bend_y_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="0 1 0"/>
                      <geom name="finger0_unit_geom_6" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                      <body name="finger0_tip" pos="0 0 0.00325">
                        <geom name="finger0_tip_pad" size="0.0072 0.003" pos="0 0 0.003" type="capsule" contype="2" condim="4" priority="1" solref="0.01" solimp="0.7 0.95 0.004" mass="0.0009861" material="fourchamber_tip"/>
                        <site name="finger0_tip_site" size="0.0016"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="finger1_base" pos="-0.03811 -0.022 0" quat="0 0.5 0.866 0">
        <geom name="finger1_connector" size="0.008 0.008 0.00325" pos="0 0 0.00325" type="box" contype="2" mass="0.00178" material="fourchamber_silicone_dark"/>
        <body name="finger1_unit_0" pos="0 0 0.00975">
          <joint name="finger1_bend_x_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="1 0 0"/>
          <joint name="finger1_bend_y_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="0 1 0"/>
          <geom name="finger1_unit_geom_0" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
          <body name="finger1_unit_1" pos="0 0 0.0065">
            <joint name="finger1_bend_x_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="1 0 0"/>
            <joint name="finger1_bend_y_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="0 1 0"/>
            <geom name="finger1_unit_geom_1" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
            <body name="finger1_unit_2" pos="0 0 0.0065">
              <joint name="finger1_bend_x_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="1 0 0"/>
              <joint name="finger1_bend_y_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="0 1 0"/>
              <geom name="finger1_unit_geom_2" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
              <body name="finger1_unit_3" pos="0 0 0.0065">
                <joint name="finger1_bend_x_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="1 0 0"/>
                <joint name="finger1_bend_y_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="0 1 0"/>
                <geom name="finger1_unit_geom_3" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                <body name="finger1_unit_4" pos="0 0 0.0065">
                  <joint name="finger1_bend_x_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="1 0 0"/>
                  <joint name="finger1_bend_y_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="0 1 0"/>
                  <geom name="finger1_unit_geom_4" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                  <body name="finger1_unit_5" pos="0 0 0.0065">
                    <joint name="finger1_bend_x_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="1 0 0"/>
                    <joint name="finger1_bend_y_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="0 1 0"/>
                    <geom name="finger1_unit_geom_5" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                    <body name="finger1_unit_6" pos="0 0 0.0065">
                      <joint name="finger1_bend_x_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="1 0 0"/>
                      <joint name="finger1_bend_y_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="0 1 0"/>
                      <geom name="finger1_unit_geom_6" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                      <body name="finger1_tip" pos="0 0 0.00325">
                        <geom name="finger1_tip_pad" size="0.0072 0.003" pos="0 0 0.003" type="capsule" contype="2" condim="4" priority="1" solref="0.01" solimp="0.7 0.95 0.004" mass="0.0009861" material="fourchamber_tip"/>
                        <site name="finger1_tip_site" size="0.0016"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="finger2_base" pos="0.03811 -0.022 0" quat="0 -0.5 0.866 0">
        <geom name="finger2_connector" size="0.008 0.008 0.00325" pos="0 0 0.00325" type="box" contype="2" mass="0.00178" material="fourchamber_silicone_dark"/>
        <body name="finger2_unit_0" pos="0 0 0.00975">
          <joint name="finger2_bend_x_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="1 0 0"/>
          <joint name="finger2_bend_y_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="0 1 0"/>
          <geom name="finger2_unit_geom_0" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
          <body name="finger2_unit_1" pos="0 0 0.0065">
            <joint name="finger2_bend_x_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="1 0 0"/>
            <joint name="finger2_bend_y_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="0 1 0"/>
            <geom name="finger2_unit_geom_1" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
            <body name="finger2_unit_2" pos="0 0 0.0065">
              <joint name="finger2_bend_x_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="1 0 0"/>
              <joint name="finger2_bend_y_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="0 1 0"/>
              <geom name="finger2_unit_geom_2" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
              <body name="finger2_unit_3" pos="0 0 0.0065">
                <joint name="finger2_bend_x_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="1 0 0"/>
                <joint name="finger2_bend_y_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="0 1 0"/>
                <geom name="finger2_unit_geom_3" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                <body name="finger2_unit_4" pos="0 0 0.0065">
                  <joint name="finger2_bend_x_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="1 0 0"/>
                  <joint name="finger2_bend_y_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="0 1 0"/>
                  <geom name="finger2_unit_geom_4" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                  <body name="finger2_unit_5" pos="0 0 0.0065">
                    <joint name="finger2_bend_x_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="1 0 0"/>
                    <joint name="finger2_bend_y_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="0 1 0"/>
                    <geom name="finger2_unit_geom_5" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                    <body name="finger2_unit_6" pos="0 0 0.0065">
                      <joint name="finger2_bend_x_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="1 0 0"/>
                      <joint name="finger2_bend_y_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="0 1 0"/>
                      <geom name="finger2_unit_geom_6" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                      <body name="finger2_tip" pos="0 0 0.00325">
                        <geom name="finger2_tip_pad" size="0.0072 0.003" pos="0 0 0.003" type="capsule" contype="2" condim="4" priority="1" solref="0.01" solimp="0.7 0.95 0.004" mass="0.0009861" material="fourchamber_tip"/>
                        <site name="finger2_tip_site" size="0.0016"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="socket">
      <geom name="socket_cup" size="0.02 0.012" pos="0 0 0.012" type="cylinder" contype="0" conaffinity="0" material="fourchamber_metal"/>
      <body name="screw_bulb" pos="0 0 0.028">
        <joint name="screw_turn" solreflimit="0.002" range="-6.926 0.5" damping="1e-05" frictionloss="0.002"/>
        <joint name="screw_advance" type="slide" range="-0.004 0.002"/>
        <geom name="screw_bulb_cap" size="0.0135 0.0125" pos="0 0 0.0125" type="cylinder" friction="0.6" mass="0.009" material="fourchamber_metal"/>
        <geom name="screw_bulb_globe" size="0.03" pos="0 0 0.075" condim="4" friction="0.6" mass="0.021" material="fourchamber_glass"/>
      </body>
    </body>
  </worldbody>

  <tendon>
    <fixed name="finger0_bend_x" springlength="0">
      <joint joint="finger0_bend_x_0" coef="1"/>
      <joint joint="finger0_bend_x_1" coef="1"/>
      <joint joint="finger0_bend_x_2" coef="1"/>
      <joint joint="finger0_bend_x_3" coef="1"/>
      <joint joint="finger0_bend_x_4" coef="1"/>
      <joint joint="finger0_bend_x_5" coef="1"/>
      <joint joint="finger0_bend_x_6" coef="1"/>
    </fixed>
    <fixed name="finger0_bend_y" springlength="0">
      <joint joint="finger0_bend_y_0" coef="1"/>
      <joint joint="finger0_bend_y_1" coef="1"/>
      <joint joint="finger0_bend_y_2" coef="1"/>
      <joint joint="finger0_bend_y_3" coef="1"/>
      <joint joint="finger0_bend_y_4" coef="1"/>
      <joint joint="finger0_bend_y_5" coef="1"/>
      <joint joint="finger0_bend_y_6" coef="1"/>
    </fixed>
    <fixed name="finger1_bend_x" springlength="0">
      <joint joint="finger1_bend_x_0" coef="1"/>
      <joint joint="finger1_bend_x_1" coef="1"/>
      <joint joint="finger1_bend_x_2" coef="1"/>
      <joint joint="finger1_bend_x_3" coef="1"/>
      <joint joint="finger1_bend_x_4" coef="1"/>
      <joint joint="finger1_bend_x_5" coef="1"/>
      <joint joint="finger1_bend_x_6" coef="1"/>
    </fixed>
    <fixed name="finger1_bend_y" springlength="0">
      <joint joint="finger1_bend_y_0" coef="1"/>
      <joint joint="finger1_bend_y_1" coef="1"/>
      <joint joint="finger1_bend_y_2" coef="1"/>
      <joint joint="finger1_bend_y_3" coef="1"/>
      <joint joint="finger1_bend_y_4" coef="1"/>
      <joint joint="finger1_bend_y_5" coef="1"/>
      <joint joint="finger1_bend_y_6" coef="1"/>
    </fixed>
    <fixed name="finger2_bend_x" springlength="0">
      <joint joint="finger2_bend_x_0" coef="1"/>
      <joint joint="finger2_bend_x_1" coef="1"/>
      <joint joint="finger2_bend_x_2" coef="1"/>
      <joint joint="finger2_bend_x_3" coef="1"/>
      <joint joint="finger2_bend_x_4" coef="1"/>
      <joint joint="finger2_bend_x_5" coef="1"/>
      <joint joint="finger2_bend_x_6" coef="1"/>
    </fixed>
    <fixed name="finger2_bend_y" springlength="0">
      <joint joint="finger2_bend_y_0" coef="1"/>
      <joint joint="finger2_bend_y_1" coef="1"/>
      <joint joint="finger2_bend_y_2" coef="1"/>
      <joint joint="finger2_bend_y_3" coef="1"/>
      <joint joint="finger2_bend_y_4" coef="1"/>
      <joint joint="finger2_bend_y_5" coef="1"/>
      <joint joint="finger2_bend_y_6" coef="1"/>
    </fixed>
  </tendon>

  <equality>
    <joint name="thread" joint1="screw_turn" joint2="screw_advance" polycoef="0 1732 0 0 0" solref="0.002"/>
  </equality>

  <actuator>
    <general name="finger0_bend_x" tendon="finger0_bend_x" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="finger0_bend_y" tendon="finger0_bend_y" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="finger1_bend_x" tendon="finger1_bend_x" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="finger1_bend_y" tendon="finger1_bend_y" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="finger2_bend_x" tendon="finger2_bend_x" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="finger2_bend_y" tendon="finger2_bend_y" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="palm_lift" joint="palm_lift" ctrlrange="-0.05 0.15" input="pos" biastype="affine" gainprm="3000" biasprm="0 -3000"/>
  </actuator>

  <keyframe>
    <key name="home"/>
  </keyframe>
</mujoco>
