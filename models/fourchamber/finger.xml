<mujoco model="fourchamber finger">
  <compiler angle="radian"/>

  <option timestep="0.001" integrator="implicitfast"/>

  <size nkey="1"/>

  <asset>
    <material name="fourchamber_silicone" rgba="0.85 0.85 0.8 1"/>
    <material name="fourchamber_silicone_dark" rgba="0.55 0.6 0.65 1"/>
    <material name="fourchamber_tip" rgba="0.9 0.45 0.2 1"/>
  </asset>

  <worldbody>
    <camera name="front" quat="0.7071 0.7071 0 0" pos="0 -0.25 0.04"/>
    <camera name="tracking" target="finger_tip" pos="0.15 -0.15 0.08" mode="targetbodycom"/>
    <body name="mount" pos="0 0 0.088">
      <geom name="mount_plate" size="0.015 0.015 0.003" pos="0 0 0.003" type="box" contype="0" conaffinity="0" material="fourchamber_silicone_dark"/>
      <body name="finger_base" quat="0 1 0 0">
        <geom name="finger_connector" size="0.008 0.008 0.00325" pos="0 0 0.00325" type="box" contype="2" mass="0.00178" material="fourchamber_silicone_dark"/>
        <body name="finger_unit_0" pos="0 0 0.00975">
          <joint name="finger_bend_x_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="1 0 0"/>
          <joint name="finger_bend_y_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="0 1 0"/>
          <geom name="finger_unit_geom_0" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
          <body name="finger_unit_1" pos="0 0 0.0065">
            <joint name="finger_bend_x_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="1 0 0"/>
            <joint name="finger_bend_y_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="0 1 0"/>
            <geom name="finger_unit_geom_1" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
            <body name="finger_unit_2" pos="0 0 0.0065">
              <joint name="finger_bend_x_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="1 0 0"/>
              <joint name="finger_bend_y_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="0 1 0"/>
              <geom name="finger_unit_geom_2" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
              <body name="finger_unit_3" pos="0 0 0.0065">
                <joint name="finger_bend_x_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="1 0 0"/>
                <joint name="finger_bend_y_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="0 1 0"/>
                <geom name="finger_unit_geom_3" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                <body name="finger_unit_4" pos="0 0 0.0065">
                  <joint name="finger_bend_x_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="1 0 0"/>
                  <joint name="finger_bend_y_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="0 1 0"/>
                  <geom name="finger_unit_geom_4" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                  <body name="finger_unit_5" pos="0 0 0.0065">
                    <joint name="finger_bend_x_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="1 0 0"/>
                    <joint name="finger_bend_y_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="0 1 0"/>
                    <geom name="finger_unit_geom_5" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                    <body name="finger_unit_6" pos="0 0 0.0065">
                      <joint name="finger_bend_x_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="1 0 0"/>
                      <joint name="finger_bend_y_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="0 1 0"/>
                      <geom name="finger_unit_geom_6" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                      <body name="finger_tip" pos="0 0 0.00325">
                        <geom name="finger_tip_pad" size="0.0072 0.003" pos="0 0 0.003" type="capsule" contype="2" condim="4" priority="1" solref="0.01" solimp="0.7 0.95 0.004" mass="0.0009861" material="fourchamber_tip"/>
                        <site name="finger_tip_site" size="0.0016"/>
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
  </worldbody>

  <tendon>
    <fixed name="finger_bend_x" springlength="0">
      <joint joint="finger_bend_x_0" coef="1"/>
      <joint joint="finger_bend_x_1" coef="1"/>
      <joint joint="finger_bend_x_2" coef="1"/>
      <joint joint="finger_bend_x_3" coef="1"/>
      <joint joint="finger_bend_x_4" coef="1"/>
      <joint joint="finger_bend_x_5" coef="1"/>
      <joint joint="finger_bend_x_6" coef="1"/>
    </fixed>
    <fixed name="finger_bend_y" springlength="0">
      <joint joint="finger_bend_y_0" coef="1"/>
      <joint joint="finger_bend_y_1" coef="1"/>
      <joint joint="finger_bend_y_2" coef="1"/>
      <joint joint="finger_bend_y_3" coef="1"/>
      <joint joint="finger_bend_y_4" coef="1"/>
      <joint joint="finger_bend_y_5" coef="1"/>
      <joint joint="finger_bend_y_6" coef="1"/>
    </fixed>
  </tendon>

  <actuator>
    <general name="finger_bend_x" tendon="finger_bend_x" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="finger_bend_y" tendon="finger_bend_y" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
  </actuator>

  <keyframe>
    <key name="home"/>
  </keyframe>
</mujoco>
