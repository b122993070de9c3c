<mujoco model="crawler">
  <compiler angle="radian"/>

  <option timestep="0.0005" impratio="10" integrator="implicitfast" cone="elliptic"/>

  <size nkey="1"/>

  <asset>
    <material name="fourchamber_silicone" rgba="0.85 0.85 0.8 1"/>
    <material name="fourchamber_silicone_dark" rgba="0.55 0.6 0.65 1"/>
    <material name="fourchamber_tip" rgba="0.9 0.45 0.2 1"/>
    <material name="crawler_hub" rgba="0.35 0.4 0.45 1"/>
    <material name="crawler_cup" rgba="0.25 0.5 0.8 1"/>
  </asset>

  <worldbody>
    <body name="hub" pos="0 0 0.012">
      <joint name="root" type="free"/>
      <geom name="hub" size="0.01 0.008 0.008" type="box" contype="2" mass="0.006" material="crawler_hub"/>
      <site name="centroid" size="0.002" group="4"/>
      <camera name="tracking" quat="0.8349 0.5504 0 0" pos="0 -0.35 0.15" mode="trackcom"/>
      <camera name="top" pos="0 0 0.45" mode="trackcom"/>
      <body name="front_base" pos="0.01 0 0" quat="-0.5 0.5 -0.5 0.5">
        <geom name="front_connector" size="0.008 0.008 0.00325" pos="0 0 0.00325" type="box" contype="2" mass="0.00178" material="fourchamber_silicone_dark"/>
        <body name="front_unit_0" pos="0 0 0.00975">
          <joint name="front_bend_x_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="1 0 0"/>
          <joint name="front_bend_y_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="0 1 0"/>
          <geom name="front_unit_geom_0" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
          <body name="front_unit_1" pos="0 0 0.0065">
            <joint name="front_bend_x_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="1 0 0"/>
            <joint name="front_bend_y_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="0 1 0"/>
            <geom name="front_unit_geom_1" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
            <body name="front_unit_2" pos="0 0 0.0065">
              <joint name="front_bend_x_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="1 0 0"/>
              <joint name="front_bend_y_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="0 1 0"/>
              <geom name="front_unit_geom_2" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
              <body name="front_unit_3" pos="0 0 0.0065">
                <joint name="front_bend_x_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="1 0 0"/>
                <joint name="front_bend_y_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="0 1 0"/>
                <geom name="front_unit_geom_3" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                <body name="front_unit_4" pos="0 0 0.0065">
                  <joint name="front_bend_x_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="1 0 0"/>
                  <joint name="front_bend_y_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="0 1 0"/>
                  <geom name="front_unit_geom_4" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                  <body name="front_unit_5" pos="0 0 0.0065">
                    <joint name="front_bend_x_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="1 0 0"/>
                    <joint name="front_bend_y_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="0 1 0"/>
                    <geom name="front_unit_geom_5" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                    <body name="front_unit_6" pos="0 0 0.0065">
                      <joint name="front_bend_x_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="1 0 0"/>
                      <joint name="front_bend_y_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="0 1 0"/>
                      <geom name="front_unit_geom_6" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                      <body name="front_tip" pos="0 0 0.00325">
                        <geom name="front_tip_pad" size="0.0072 0.003" pos="0 0 0.003" type="capsule" contype="0" conaffinity="0" condim="4" group="2" priority="1" solref="0.01" solimp="0.7 0.95 0.004" mass="0.0009861" material="fourchamber_tip"/>
                        <geom name="front_stem" size="0.00125 0.004" pos="0 0.004 0.006" quat="0.7071 0.7071 0 0" type="capsule" contype="2" mass="0.0005" material="crawler_cup"/>
                        <site name="front_tip_site" size="0.0016"/>
                        <body name="front_cup" pos="0 0.008 0.006" quat="0.5 0.5 -0.5 0.5">
                          <joint name="front_bellows_pitch" stiffness="0.0001" range="-1.6 1.6" damping="0.0002" axis="0 1 0"/>
                          <joint name="front_bellows_roll" stiffness="0.02" range="-1.6 1.6" damping="0.0002" axis="1 0 0"/>
                          <geom name="front_cup_pad" size="0.0075 0.002" pos="0 0 -0.002" type="cylinder" contype="2" solref="0.002" margin="0.001" gap="0.001" mass="0.0015" material="crawler_cup"/>
                          <site name="front_cup_center" size="0.001" pos="0 0 -0.004" group="4"/>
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
      <body name="rear_base" pos="-0.01 0 0" quat="0.5 -0.5 -0.5 0.5">
        <geom name="rear_connector" size="0.008 0.008 0.00325" pos="0 0 0.00325" type="box" contype="2" mass="0.00178" material="fourchamber_silicone_dark"/>
        <body name="rear_unit_0" pos="0 0 0.00975">
          <joint name="rear_bend_x_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="1 0 0"/>
          <joint name="rear_bend_y_0" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001462" axis="0 1 0"/>
          <geom name="rear_unit_geom_0" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
          <body name="rear_unit_1" pos="0 0 0.0065">
            <joint name="rear_bend_x_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="1 0 0"/>
            <joint name="rear_bend_y_1" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.00123" axis="0 1 0"/>
            <geom name="rear_unit_geom_1" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
            <body name="rear_unit_2" pos="0 0 0.0065">
              <joint name="rear_bend_x_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="1 0 0"/>
              <joint name="rear_bend_y_2" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.001026" axis="0 1 0"/>
              <geom name="rear_unit_geom_2" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
              <body name="rear_unit_3" pos="0 0 0.0065">
                <joint name="rear_bend_x_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="1 0 0"/>
                <joint name="rear_bend_y_3" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0008567" axis="0 1 0"/>
                <geom name="rear_unit_geom_3" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                <body name="rear_unit_4" pos="0 0 0.0065">
                  <joint name="rear_bend_x_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="1 0 0"/>
                  <joint name="rear_bend_y_4" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0007278" axis="0 1 0"/>
                  <geom name="rear_unit_geom_4" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                  <body name="rear_unit_5" pos="0 0 0.0065">
                    <joint name="rear_bend_x_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="1 0 0"/>
                    <joint name="rear_bend_y_5" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006441" axis="0 1 0"/>
                    <geom name="rear_unit_geom_5" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                    <body name="rear_unit_6" pos="0 0 0.0065">
                      <joint name="rear_bend_x_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="1 0 0"/>
                      <joint name="rear_bend_y_6" stiffness="0.1598" range="-0.5 0.5" armature="1.124e-06" damping="0.0006033" axis="0 1 0"/>
                      <geom name="rear_unit_geom_6" size="0.008 0.008 0.0025" type="box" contype="2" mass="0.0009571" material="fourchamber_silicone"/>
                      <body name="rear_tip" pos="0 0 0.00325">
                        <geom name="rear_tip_pad" size="0.0072 0.003" pos="0 0 0.003" type="capsule" contype="0" conaffinity="0" condim="4" group="2" priority="1" solref="0.01" solimp="0.7 0.95 0.004" mass="0.0009861" material="fourchamber_tip"/>
                        <geom name="rear_stem" size="0.00125 0.004" pos="0 0.004 0.006" quat="0.7071 0.7071 0 0" type="capsule" contype="2" mass="0.0005" material="crawler_cup"/>
                        <site name="rear_tip_site" size="0.0016"/>
                        <body name="rear_cup" pos="0 0.008 0.006" quat="-0.5 -0.5 -0.5 0.5">
                          <joint name="rear_bellows_pitch" stiffness="0.0001" range="-1.6 1.6" damping="0.0002" axis="0 1 0"/>
                          <joint name="rear_bellows_roll" stiffness="0.02" range="-1.6 1.6" damping="0.0002" axis="1 0 0"/>
                          <geom name="rear_cup_pad" size="0.0075 0.002" pos="0 0 -0.002" type="cylinder" contype="2" solref="0.002" margin="0.001" gap="0.001" mass="0.0015" material="crawler_cup"/>
                          <site name="rear_cup_center" size="0.001" pos="0 0 -0.004" group="4"/>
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
    </body>
  </worldbody>

  <tendon>
    <fixed name="front_bend_x" springlength="0">
      <joint joint="front_bend_x_0" coef="1"/>
      <joint joint="front_bend_x_1" coef="1"/>
      <joint joint="front_bend_x_2" coef="1"/>
      <joint joint="front_bend_x_3" coef="1"/>
      <joint joint="front_bend_x_4" coef="1"/>
      <joint joint="front_bend_x_5" coef="1"/>
      <joint joint="front_bend_x_6" coef="1"/>
    </fixed>
    <fixed name="front_bend_y" springlength="0">
      <joint joint="front_bend_y_0" coef="1"/>
      <joint joint="front_bend_y_1" coef="1"/>
      <joint joint="front_bend_y_2" coef="1"/>
      <joint joint="front_bend_y_3" coef="1"/>
      <joint joint="front_bend_y_4" coef="1"/>
      <joint joint="front_bend_y_5" coef="1"/>
      <joint joint="front_bend_y_6" coef="1"/>
    </fixed>
    <fixed name="rear_bend_x" springlength="0">
      <joint joint="rear_bend_x_0" coef="1"/>
      <joint joint="rear_bend_x_1" coef="1"/>
      <joint joint="rear_bend_x_2" coef="1"/>
      <joint joint="rear_bend_x_3" coef="1"/>
      <joint joint="rear_bend_x_4" coef="1"/>
      <joint joint="rear_bend_x_5" coef="1"/>
      <joint joint="rear_bend_x_6" coef="1"/>
    </fixed>
    <fixed name="rear_bend_y" springlength="0">
      <joint joint="rear_bend_y_0" coef="1"/>
      <joint joint="rear_bend_y_1" coef="1"/>
      <joint joint="rear_bend_y_2" coef="1"/>
      <joint joint="rear_bend_y_3" coef="1"/>
      <joint joint="rear_bend_y_4" coef="1"/>
      <joint joint="rear_bend_y_5" coef="1"/>
      <joint joint="rear_bend_y_6" coef="1"/>
    </fixed>
  </tendon>

  <actuator>
    <general name="front_bend_x" tendon="front_bend_x" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="front_bend_y" tendon="front_bend_y" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="rear_bend_x" tendon="rear_bend_x" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="rear_bend_y" tendon="rear_bend_y" ctrlrange="-0.02646 0.02646" ctrllimited="true"/>
    <general name="front_suction" body="front_cup" ctrlrange="0 40000" ctrllimited="true" gainprm="7.854e-05"/>
    <general name="rear_suction" body="rear_cup" ctrlrange="0 40000" ctrllimited="true" gainprm="7.854e-05"/>
  </actuator>

  <sensor>
    <framepos objtype="site" objname="centroid" name="framepos_centroid"/>
    <framequat objtype="site" objname="centroid" name="framequat_centroid"/>
    <framepos objtype="site" objname="front_cup_center" name="framepos_front_cup"/>
    <framepos objtype="site" objname="rear_cup_center" name="framepos_rear_cup"/>
  </sensor>

  <keyframe>
    <key name="home"/>
  </keyframe>
</mujoco>
