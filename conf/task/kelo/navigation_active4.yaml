# KELO navigation with active wheel control: 4 module speeds (AS2) in [-60, 60] rad/s (Table IV).
defaults:
  - /task/kelo/navigation@_here_
  - _self_
name: navigation_active4
base_control: active4
