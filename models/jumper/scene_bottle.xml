<mujoco model="jumper bottle scene">
  <include file="jumper.xml"/>
  <include file="../common/visual.xml"/>
  <include file="../common/skybox.xml"/>
  <include file="../common/materials.xml"/>

  <statistic center="0.05 0 0.05" extent="0.3"/>
  <asset>
    <mesh name="bottle" file="assets/bottle.obj"/>
  </asset>

  <worldbody>
    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="1 1 0.05" material="grid"
          friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
    <camera name="side" pos="0.06 -0.5 0.1" xyaxes="1 0 0 0 0.1 1"/>
    <body name="bottle">
      <geom name="bottle_glass" type="mesh" mesh="bottle" material="glass" contype="0" conaffinity="0" group="2"/>
      <geom name="bottle_wall_0" type="box" group="3" rgba=".6 .8 .9 0" pos="0.0615 0 0.0425" quat="1 0 0 0" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_1" type="box" group="3" rgba=".6 .8 .9 0" pos="0.06032 0.012 0.0425" quat="0.9952 0 0 0.09802" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_2" type="box" group="3" rgba=".6 .8 .9 0" pos="0.05682 0.02354 0.0425" quat="0.9808 0 0 0.1951" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_3" type="box" group="3" rgba=".6 .8 .9 0" pos="0.05114 0.03417 0.0425" quat="0.9569 0 0 0.2903" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_4" type="box" group="3" rgba=".6 .8 .9 0" pos="0.04349 0.04349 0.0425" quat="0.9239 0 0 0.3827" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_5" type="box" group="3" rgba=".6 .8 .9 0" pos="0.03417 0.05114 0.0425" quat="0.8819 0 0 0.4714" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_6" type="box" group="3" rgba=".6 .8 .9 0" pos="0.02354 0.05682 0.0425" quat="0.8315 0 0 0.5556" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_7" type="box" group="3" rgba=".6 .8 .9 0" pos="0.012 0.06032 0.0425" quat="0.773 0 0 0.6344" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_8" type="box" group="3" rgba=".6 .8 .9 0" pos="3.766e-18 0.0615 0.0425" quat="0.7071 0 0 0.7071" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_9" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.012 0.06032 0.0425" quat="0.6344 0 0 0.773" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_10" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.02354 0.05682 0.0425" quat="0.5556 0 0 0.8315" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_11" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.03417 0.05114 0.0425" quat="0.4714 0 0 0.8819" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_12" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.04349 0.04349 0.0425" quat="0.3827 0 0 0.9239" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_13" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.05114 0.03417 0.0425" quat="0.2903 0 0 0.9569" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_14" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.05682 0.02354 0.0425" quat="0.1951 0 0 0.9808" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_15" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.06032 0.012 0.0425" quat="0.09802 0 0 0.9952" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_16" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.0615 7.532e-18 0.0425" quat="6.123e-17 0 0 1" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_17" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.06032 -0.012 0.0425" quat="-0.09802 0 0 0.9952" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_18" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.05682 -0.02354 0.0425" quat="-0.1951 0 0 0.9808" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_19" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.05114 -0.03417 0.0425" quat="-0.2903 0 0 0.9569" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_20" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.04349 -0.04349 0.0425" quat="-0.3827 0 0 0.9239" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_21" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.03417 -0.05114 0.0425" quat="-0.4714 0 0 0.8819" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_22" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.02354 -0.05682 0.0425" quat="-0.5556 0 0 0.8315" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_23" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.012 -0.06032 0.0425" quat="-0.6344 0 0 0.773" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_24" type="box" group="3" rgba=".6 .8 .9 0" pos="-1.13e-17 -0.0615 0.0425" quat="-0.7071 0 0 0.7071" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_25" type="box" group="3" rgba=".6 .8 .9 0" pos="0.012 -0.06032 0.0425" quat="-0.773 0 0 0.6344" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_26" type="box" group="3" rgba=".6 .8 .9 0" pos="0.02354 -0.05682 0.0425" quat="-0.8315 0 0 0.5556" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_27" type="box" group="3" rgba=".6 .8 .9 0" pos="0.03417 -0.05114 0.0425" quat="-0.8819 0 0 0.4714" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_28" type="box" group="3" rgba=".6 .8 .9 0" pos="0.04349 -0.04349 0.0425" quat="-0.9239 0 0 0.3827" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_29" type="box" group="3" rgba=".6 .8 .9 0" pos="0.05114 -0.03417 0.0425" quat="-0.9569 0 0 0.2903" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_30" type="box" group="3" rgba=".6 .8 .9 0" pos="0.05682 -0.02354 0.0425" quat="-0.9808 0 0 0.1951" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_31" type="box" group="3" rgba=".6 .8 .9 0" pos="0.06032 -0.012 0.0425" quat="-0.9952 0 0 0.09802" size="0.0015 0.006205 0.0425" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_32" type="box" group="3" rgba=".6 .8 .9 0" pos="0.04389 0 0.09871" quat="0.8923 0 -0.4514 0" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_33" type="box" group="3" rgba=".6 .8 .9 0" pos="0.04305 0.008562 0.09871" quat="0.888 0.04425 -0.4493 0.08746" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_34" type="box" group="3" rgba=".6 .8 .9 0" pos="0.04055 0.0168 0.09871" quat="0.8752 0.08807 -0.4428 0.1741" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_35" type="box" group="3" rgba=".6 .8 .9 0" pos="0.03649 0.02438 0.09871" quat="0.8539 0.131 -0.432 0.259" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_36" type="box" group="3" rgba=".6 .8 .9 0" pos="0.03103 0.03103 0.09871" quat="0.8244 0.1728 -0.4171 0.3415" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_37" type="box" group="3" rgba=".6 .8 .9 0" pos="0.02438 0.03649 0.09871" quat="0.7869 0.2128 -0.3981 0.4206" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_38" type="box" group="3" rgba=".6 .8 .9 0" pos="0.0168 0.04055 0.09871" quat="0.7419 0.2508 -0.3754 0.4957" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_39" type="box" group="3" rgba=".6 .8 .9 0" pos="0.008562 0.04305 0.09871" quat="0.6898 0.2864 -0.349 0.5661" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_40" type="box" group="3" rgba=".6 .8 .9 0" pos="2.687e-18 0.04389 0.09871" quat="0.6309 0.3192 -0.3192 0.6309" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_41" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.008562 0.04305 0.09871" quat="0.5661 0.349 -0.2864 0.6898" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_42" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.0168 0.04055 0.09871" quat="0.4957 0.3754 -0.2508 0.7419" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_43" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.02438 0.03649 0.09871" quat="0.4206 0.3981 -0.2128 0.7869" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_44" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.03103 0.03103 0.09871" quat="0.3415 0.4171 -0.1728 0.8244" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_45" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.03649 0.02438 0.09871" quat="0.259 0.432 -0.131 0.8539" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_46" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.04055 0.0168 0.09871" quat="0.1741 0.4428 -0.08807 0.8752" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_47" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.04305 0.008562 0.09871" quat="0.08746 0.4493 -0.04425 0.888" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_48" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.04389 5.375e-18 0.09871" quat="5.464e-17 0.4514 -2.764e-17 0.8923" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_49" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.04305 -0.008562 0.09871" quat="-0.08746 0.4493 0.04425 0.888" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_50" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.04055 -0.0168 0.09871" quat="-0.1741 0.4428 0.08807 0.8752" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_51" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.03649 -0.02438 0.09871" quat="-0.259 0.432 0.131 0.8539" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_52" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.03103 -0.03103 0.09871" quat="-0.3415 0.4171 0.1728 0.8244" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_53" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.02438 -0.03649 0.09871" quat="-0.4206 0.3981 0.2128 0.7869" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_54" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.0168 -0.04055 0.09871" quat="-0.4957 0.3754 0.2508 0.7419" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_55" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.008562 -0.04305 0.09871" quat="-0.5661 0.349 0.2864 0.6898" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_56" type="box" group="3" rgba=".6 .8 .9 0" pos="-8.062e-18 -0.04389 0.09871" quat="-0.6309 0.3192 0.3192 0.6309" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_57" type="box" group="3" rgba=".6 .8 .9 0" pos="0.008562 -0.04305 0.09871" quat="-0.6898 0.2864 0.349 0.5661" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_58" type="box" group="3" rgba=".6 .8 .9 0" pos="0.0168 -0.04055 0.09871" quat="-0.7419 0.2508 0.3754 0.4957" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_59" type="box" group="3" rgba=".6 .8 .9 0" pos="0.02438 -0.03649 0.09871" quat="-0.7869 0.2128 0.3981 0.4206" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_60" type="box" group="3" rgba=".6 .8 .9 0" pos="0.03103 -0.03103 0.09871" quat="-0.8244 0.1728 0.4171 0.3415" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_61" type="box" group="3" rgba=".6 .8 .9 0" pos="0.03649 -0.02438 0.09871" quat="-0.8539 0.131 0.432 0.259" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_62" type="box" group="3" rgba=".6 .8 .9 0" pos="0.04055 -0.0168 0.09871" quat="-0.8752 0.08807 0.4428 0.1741" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_63" type="box" group="3" rgba=".6 .8 .9 0" pos="0.04305 -0.008562 0.09871" quat="-0.888 0.04425 0.4493 0.08746" size="0.0015 0.006205 0.0211" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_64" type="box" group="3" rgba=".6 .8 .9 0" pos="0.0275 0 0.12" quat="1 0 0 0" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_65" type="box" group="3" rgba=".6 .8 .9 0" pos="0.02697 0.005365 0.12" quat="0.9952 0 0 0.09802" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_66" type="box" group="3" rgba=".6 .8 .9 0" pos="0.02541 0.01052 0.12" quat="0.9808 0 0 0.1951" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_67" type="box" group="3" rgba=".6 .8 .9 0" pos="0.02287 0.01528 0.12" quat="0.9569 0 0 0.2903" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_68" type="box" group="3" rgba=".6 .8 .9 0" pos="0.01945 0.01945 0.12" quat="0.9239 0 0 0.3827" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_69" type="box" group="3" rgba=".6 .8 .9 0" pos="0.01528 0.02287 0.12" quat="0.8819 0 0 0.4714" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_70" type="box" group="3" rgba=".6 .8 .9 0" pos="0.01052 0.02541 0.12" quat="0.8315 0 0 0.5556" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_71" type="box" group="3" rgba=".6 .8 .9 0" pos="0.005365 0.02697 0.12" quat="0.773 0 0 0.6344" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_72" type="box" group="3" rgba=".6 .8 .9 0" pos="1.684e-18 0.0275 0.12" quat="0.7071 0 0 0.7071" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_73" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.005365 0.02697 0.12" quat="0.6344 0 0 0.773" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_74" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.01052 0.02541 0.12" quat="0.5556 0 0 0.8315" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_75" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.01528 0.02287 0.12" quat="0.4714 0 0 0.8819" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_76" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.01945 0.01945 0.12" quat="0.3827 0 0 0.9239" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_77" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.02287 0.01528 0.12" quat="0.2903 0 0 0.9569" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_78" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.02541 0.01052 0.12" quat="0.1951 0 0 0.9808" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_79" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.02697 0.005365 0.12" quat="0.09802 0 0 0.9952" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_80" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.0275 3.368e-18 0.12" quat="6.123e-17 0 0 1" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_81" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.02697 -0.005365 0.12" quat="-0.09802 0 0 0.9952" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_82" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.02541 -0.01052 0.12" quat="-0.1951 0 0 0.9808" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_83" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.02287 -0.01528 0.12" quat="-0.2903 0 0 0.9569" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_84" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.01945 -0.01945 0.12" quat="-0.3827 0 0 0.9239" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_85" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.01528 -0.02287 0.12" quat="-0.4714 0 0 0.8819" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_86" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.01052 -0.02541 0.12" quat="-0.5556 0 0 0.8315" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_87" type="box" group="3" rgba=".6 .8 .9 0" pos="-0.005365 -0.02697 0.12" quat="-0.6344 0 0 0.773" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_88" type="box" group="3" rgba=".6 .8 .9 0" pos="-5.052e-18 -0.0275 0.12" quat="-0.7071 0 0 0.7071" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_89" type="box" group="3" rgba=".6 .8 .9 0" pos="0.005365 -0.02697 0.12" quat="-0.773 0 0 0.6344" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_90" type="box" group="3" rgba=".6 .8 .9 0" pos="0.01052 -0.02541 0.12" quat="-0.8315 0 0 0.5556" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_91" type="box" group="3" rgba=".6 .8 .9 0" pos="0.01528 -0.02287 0.12" quat="-0.8819 0 0 0.4714" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_92" type="box" group="3" rgba=".6 .8 .9 0" pos="0.01945 -0.01945 0.12" quat="-0.9239 0 0 0.3827" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_93" type="box" group="3" rgba=".6 .8 .9 0" pos="0.02287 -0.01528 0.12" quat="-0.9569 0 0 0.2903" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_94" type="box" group="3" rgba=".6 .8 .9 0" pos="0.02541 -0.01052 0.12" quat="-0.9808 0 0 0.1951" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
      <geom name="bottle_wall_95" type="box" group="3" rgba=".6 .8 .9 0" pos="0.02697 -0.005365 0.12" quat="-0.9952 0 0 0.09802" size="0.0015 0.002689 0.01" friction="0.8 0.005 0.0001" solref="0.0002 1.0"/>
    </body>
  </worldbody>
</mujoco>
