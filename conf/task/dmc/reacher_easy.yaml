defaults:
  - /task/dmc/base@_here_
  - _self_
name: reacher_easy
