defaults:
  - /task/kitchen/base@_here_
  - _self_
name: top_left_burner
