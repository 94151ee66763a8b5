defaults:
  - /task/obstructed/base@_here_
  - _self_
name: lift
