# KELO navigation with active wheel control: 8 hub-wheel speeds (AS3) in [-60, 60] rad/s (Table IV).
defaults:
  - /task/kelo/navigation@_here_
  - _self_
name: navigation_active8
base_control: active8
