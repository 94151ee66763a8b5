defaults:
  - /task/dmc/base@_here_
  - _self_
name: walker_walk
# DrQ-v2's official preset for this task (cfgs/task/walker_walk.yaml: easy)
drqv2: {stddev_schedule: "linear(1.0,0.1,100000)", nstep: 1, batch_size: 512}
