<mujoco>
  <!-- A smooth gradient (dm_control's suite skybox without its random stars, at 128 px a face):
       every run copies its compiled model, and the suite's 800 px stars made that 11.8 MB. -->
  <asset>
    <texture name="skybox" type="skybox" builtin="gradient" rgb1=".4 .6 .8" rgb2="0 0 0" width="128" height="128"/>
  </asset>
</mujoco>
