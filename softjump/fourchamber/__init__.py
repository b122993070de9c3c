"""The four-chamber omnidirectional PneuNet actuator (seed 001): finger, gripper, crawler."""
