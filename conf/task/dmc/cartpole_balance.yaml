defaults:
  - /task/dmc/base@_here_
  - _self_
name: cartpole_balance
# DrQ-v2's official preset for this task (cfgs/task/cartpole_balance.yaml: easy)
drqv2: {stddev_schedule: "linear(1.0,0.1,100000)"}
