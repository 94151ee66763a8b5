defaults:
  - /task/dmc/base@_here_
  - _self_
name: finger_spin
# DrQ-v2's official preset for this task (cfgs/task/finger_spin.yaml: easy)
drqv2: {stddev_schedule: "linear(1.0,0.1,100000)"}
