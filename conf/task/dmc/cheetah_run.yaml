defaults:
  - /task/dmc/base@_here_
  - _self_
name: cheetah_run
# DrQ-v2's official preset for this task (cfgs/task/cheetah_run.yaml: medium)
drqv2: {stddev_schedule: "linear(1.0,0.1,500000)"}
