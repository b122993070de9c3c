"""The BH-SBA bistable spine actuator (seed 002) and its SBA / H-SBA counterparts.

`params` (physical parameters), `analytic` (the seed's energy model S-1 ... S-11), `driver`
(joint-torque driver), MJCF: `rig_parts` (shared parts), `swing_model`, `crawler_model`,
`swimmer_model`, `gripper_model` (one builder per rig), `model` (scenes, dispatch, compile);
experiments: `swing` (swing, blocking force), `crawl`, `swim`, `grip` (payload), `experiment`
(shared checks, the gait's command), `design` (pretension), `policies` (the tasks'
scripted policies). The actuator's mechanics come from
`models/bhsba/calibration/sba.json`.
"""
