defaults:
  - /task/robosuite/base@_here_
  - _self_
name: door
