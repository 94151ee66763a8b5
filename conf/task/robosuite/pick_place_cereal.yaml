defaults:
  - /task/robosuite/base@_here_
  - _self_
name: pick_place_cereal
