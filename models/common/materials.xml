<mujoco>
  <!-- Shared materials (after dm_control suite/common/materials.xml). -->
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".1 .2 .3" rgb2=".2 .3 .4" width="300" height="300" mark="edge" markrgb=".2 .3 .4"/>
    <material name="grid" texture="grid" texrepeat="1 1" texuniform="true" reflectance=".2"/>
    <material name="silicone" rgba=".85 .85 .8 1"/>
    <material name="silicone_dark" rgba=".55 .6 .65 1"/>
    <material name="active" rgba=".9 .45 .2 1"/>
    <material name="prop" rgba=".5 .45 .4 1"/>
    <material name="glass" rgba=".6 .8 .9 .35"/>
    <material name="metal" rgba=".7 .7 .72 1"/>
    <material name="target" rgba=".2 .8 .3 .5"/>
    <!-- dm_control's reward colours (suite.base._set_reward_colors blends default -> highlight). -->
    <material name="target_default" rgba=".2 .8 .3 .5"/>
    <material name="target_highlight" rgba=".1 1 .2 .8"/>
    <material name="self" rgba=".7 .5 .3 1"/>
    <material name="self_default" rgba=".7 .5 .3 1"/>
    <material name="self_highlight" rgba="0 .5 .3 1"/>
    <material name="effector" rgba=".7 .4 .2 1"/>
    <material name="effector_default" rgba=".7 .4 .2 1"/>
    <material name="effector_highlight" rgba="0 .5 .3 1"/>
  </asset>
</mujoco>
