defaults:
  - /task/dmc/base@_here_
  - _self_
name: cartpole_swingup
# DrQ-v2's official preset for this task (cfgs/task/cartpole_swingup.yaml: easy)
drqv2: {stddev_schedule: "linear(1.0,0.1,100000)"}
