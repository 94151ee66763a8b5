defaults:
  - /task/robosuite/base@_here_
  - _self_
name: pick_place_cereal
fixed_cameras: [agentview, birdview]   # the bins arena has no sideview: birdview, from above
