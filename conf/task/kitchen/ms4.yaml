defaults:
  - /task/kitchen/base@_here_
  - _self_
name: ms4
