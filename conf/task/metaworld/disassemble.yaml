defaults:
  - /task/metaworld/base@_here_
  - _self_
name: disassemble
