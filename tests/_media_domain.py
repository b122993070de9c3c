"""Test-only domain for the render/replay tests: a ball pushed along x while it falls.

Not a task of the package (it lives under tests/ and is registered by monkeypatching
`softjump.suite._DOMAINS`). Its motion has a closed form until the ball meets the floor:
x = F t^2 / (2 m), z = z0 - g t^2 / 2.
"""

from dm_control.mujoco import Physics as _Physics
from dm_control.rl import control
from dm_control.suite import base
from dm_control.utils import containers, rewards

SUITE = containers.TaggedTasks()

BALL_MASS_KG = 0.5  # kg
BALL_RADIUS_M = 0.05  # m
START_HEIGHT_M = 1.0  # m, ball centre at t = 0
PUSH_FORCE_N = 0.25  # N, the "push" policy's force along +x
GRAVITY_M_PER_S2 = 9.81  # m/s^2
TIMESTEP_S = 0.001  # s
_CONTROL_TIMESTEP = 0.01  # s
_TIME_LIMIT = 2.0  # s

_XML = f"""
<mujoco model="media_ball">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{TIMESTEP_S}" gravity="0 0 -{GRAVITY_M_PER_S2}"/>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".1 .2 .3" rgb2=".8 .8 .8"
      width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8"/>
    <mesh name="tetra" vertex="0 0 0  0.04 0 0  0 0.04 0  0 0 0.04"/>
    <hfield name="bumps" nrow="3" ncol="3" elevation="0 1 0 1 2 1 0 1 0" size="0.1 0.1 0.02 0.01"/>
  </asset>
  <worldbody>
    <light name="top" pos="0 0 3"/>
    <geom name="floor" type="plane" size="2 2 0.1" material="grid"/>
    <camera name="side" pos="0 -3 0.6" xyaxes="1 0 0 0 0 1"/>
    <geom name="post" type="box" pos="0.4 0.3 0.1" size="0.05 0.05 0.1" rgba=".8 .3 .3 1"/>
    <geom name="bumps" type="hfield" hfield="bumps" pos="-0.5 0.5 0"/>
    <body name="sign" pos="-0.3 0.4 0.2" euler="0.3 0.5 0.7">
      <geom name="sign_board" type="box" size="0.06 0.01 0.04" quat="0.9 0.1 0.3 0.2"/>
      <geom name="sign_pole" type="cylinder" size="0.01 0.1" pos="0 0 -0.1"/>
      <geom name="sign_knob" type="ellipsoid" size="0.02 0.03 0.01" pos="0 0 0.05"/>
      <geom name="sign_tetra" type="mesh" mesh="tetra" pos="0.05 0 0"/>
    </body>
    <body name="ball" pos="0 0 {START_HEIGHT_M}">
      <joint name="slide_x" type="slide" axis="1 0 0"/>
      <joint name="slide_z" type="slide" axis="0 0 1"/>
      <geom name="ball" type="sphere" size="{BALL_RADIUS_M}" mass="{BALL_MASS_KG}"
        rgba=".9 .7 .1 1"/>
      <geom name="marker" type="capsule" fromto="0 0 0 0.06 0 0" size="0.01" mass="0"
        contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="push" joint="slide_x" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
"""


@SUITE.add()
def push(time_limit=_TIME_LIMIT, random=None, environment_kwargs=None):
    """Ball falls while the scripted policy pushes it along +x."""
    return _env(time_limit, random, environment_kwargs)


@SUITE.add()
def drop(time_limit=_TIME_LIMIT, random=None, environment_kwargs=None):
    """Ball falls; no scripted policy (the neutral action applies)."""
    return _env(time_limit, random, environment_kwargs)


def _env(time_limit, random, environment_kwargs):
    physics = Physics.from_xml_string(_XML)
    return control.Environment(
        physics,
        Ball(random=random),
        time_limit=time_limit,
        control_timestep=_CONTROL_TIMESTEP,
        **(environment_kwargs or {}),
    )


class Physics(_Physics):
    def ball_position(self):
        """Ball centre (x, z) in m."""
        return self.named.data.qpos[["slide_x", "slide_z"]] + [0.0, START_HEIGHT_M]

    def scalar_channels(self):
        """Replay channels: height and the push force."""
        return {
            "ball_height_m": float(self.named.data.xpos["ball", "z"]),
            "push_force_n": float(self.data.actuator_force[0]),
        }


class Ball(base.Task):
    def initialize_episode(self, physics):
        physics.data.qpos[:] = 0.0
        physics.data.qvel[:] = 0.0
        super().initialize_episode(physics)

    def get_observation(self, physics):
        return {"position": physics.ball_position(), "time": physics.data.time}

    def get_reward(self, physics):
        return rewards.tolerance(physics.ball_position()[0], bounds=(0.1, 1.0), margin=0.1)


def _push_policy(env):
    import numpy as np

    action = np.array([PUSH_FORCE_N])
    return lambda time_step: action


POLICIES = {"push": _push_policy}
