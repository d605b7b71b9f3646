"""Joint angles of the demo hexapod walking a tripod gait in place while its head pans and tilts (ROS-free)."""
import math

LEGS = ("fl", "ml", "rl", "fr", "mr", "rr")
TRIPOD_A = {"fl", "mr", "rl"}  # swing together, half a period before the other three


def joint_positions(t, period=1.2, pan_period=6.0, tilt_period=4.0):
    """{joint name: angle (rad)} at time t (s)."""
    angles = {}
    for leg in LEGS:
        phase = 2 * math.pi * t / period + (0.0 if leg in TRIPOD_A else math.pi)
        lift = max(0.0, math.sin(phase))  # swing half of the cycle
        angles[leg + "_coxa_joint"] = 0.3 * math.cos(phase)
        angles[leg + "_femur_joint"] = -0.35 - 0.45 * lift  # negative: femur up
        angles[leg + "_tibia_joint"] = 0.05 + 0.35 * lift
    angles["head_pan_joint"] = 0.9 * math.sin(2 * math.pi * t / pan_period)
    angles["head_tilt_joint"] = 0.3 * math.sin(2 * math.pi * t / tilt_period)
    return angles
