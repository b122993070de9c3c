"""The BH-SBA bistable spine actuator (seed 002) and its SBA / H-SBA counterparts.

`params` (physical parameters), `analytic` (the seed's energy model S-1 ... S-11), `model` (MJCF
of the swing rig, crawler, swimmer, gripper), `simulate` (joint-torque driver, swing, crawl,
swim, payload). The actuator's mechanics come from `models/bhsba/calibration/sba.json`.
"""
