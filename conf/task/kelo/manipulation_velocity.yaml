# KELO manipulation with joint-velocity control (+-0.5 rad/s on joints 1, 2, 4; Tables VI-VII).
defaults:
  - /task/kelo/manipulation@_here_
  - _self_
name: manipulation_velocity
arm_control: velocity
