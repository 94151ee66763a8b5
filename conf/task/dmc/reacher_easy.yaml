defaults:
  - /task/dmc/base@_here_
  - _self_
name: reacher_easy
# DrQ-v2's official preset for this task (cfgs/task/reacher_easy.yaml: medium)
drqv2: {stddev_schedule: "linear(1.0,0.1,500000)"}
