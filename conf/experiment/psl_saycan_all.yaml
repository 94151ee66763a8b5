# @package _global_
# The SayCan-style baseline (PSL appendix §E.4; algos/saycan.py): the Plan module's skill-library
# prompt (plans cached in conf/psl/plans: the paper prints none), the Sequencing module from
# vision, and scripted skills in place of a learner, evaluated over 10 episodes per task on every
# task with a plan (Table C.2's three tasks, with 3 seeds of the appendix's 50 episodes, are in
# psl_tab_c2). Nothing is trained: the record is one evaluation (algos.Algorithm.learns = False).
# One seed: its episodes are the sample, so no verdict is earned (n = 1 seed). The skills get 50
# steps per stage, not PSL's 25 learner steps (Meta-World's hand moves at most 1 cm per step).
# Only Table C.2 prints SayCan numbers (MW-BinPick 1.0, MW-Assembly 0.5 ± .08, MW-Hammer 1.0).
# Run it with
#   python -m bench.reproduce experiment=psl_saycan_all hydra/launcher=local
# What it shows: 10 of 10 episodes on robosuite Lift, PickPlaceCan, OS-Lift and OS-Push, 9 on
# PickPlaceCanBread, 8 PickPlaceBread, 7 MW-BinPick, 4 PickPlaceMilk. The pick-and-place scenes
# are seen from agentview and birdview (their arena has no sideview), and bin 1, at the edge of the
# Panda's gripper-down reach, is placed into 9 cm nearer the robot than its centre (`reach_in` in
# conf/psl/plans/robosuite.yaml). On robosuite Door the Sequencing reaches the handle (the hand
# turned 90 degrees, `grasp_yaws`) but the skills do not open the door.
defaults:
  - override /budget: cpu

name: psl_saycan_all
task:
  method: psl
  obs: local_state
plan:
  prompt: skills
psl:
  stage_horizon: 50
  # §E.4's place skill releases and lifts the arm: the last stage's check (the object at its
  # target) ends the episode once the task's own success holds (robosuite's bins count an object
  # only once the hand has left it), else the stage runs on to its horizon
  last_stage_until_success: true
budget:
  total_steps: 1          # unused: a scripted policy is evaluated once
  eval_every: 1
  eval_episodes: 10

hydra:
  sweeper:
    params:
      task: robosuite/door,robosuite/lift,robosuite/nut_assembly,robosuite/nut_assembly_round,robosuite/nut_assembly_square,robosuite/pick_place_bread,robosuite/pick_place_can,robosuite/pick_place_can_bread,robosuite/pick_place_cereal,robosuite/pick_place_cereal_milk,robosuite/pick_place_milk,metaworld/assembly,metaworld/bin_picking,metaworld/disassemble,metaworld/hammer,kitchen/kettle,kitchen/light_switch,kitchen/microwave,kitchen/ms10,kitchen/ms3,kitchen/ms4,kitchen/ms5,kitchen/ms7,kitchen/slide_cabinet,kitchen/top_left_burner,obstructed/assembly,obstructed/lift,obstructed/push
      algo: saycan
      seed: 0

table:
  - {task: metaworld/assembly, algo: saycan, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: SayCan, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/bin_picking, algo: saycan, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: SayCan, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/hammer, algo: saycan, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: SayCan, task: MW-Hammer, metric: success_rate}}
  - {task: robosuite/door, algo: saycan, metric: success_rate}
  - {task: robosuite/lift, algo: saycan, metric: success_rate}
  - {task: robosuite/nut_assembly, algo: saycan, metric: success_rate}
  - {task: robosuite/nut_assembly_round, algo: saycan, metric: success_rate}
  - {task: robosuite/nut_assembly_square, algo: saycan, metric: success_rate}
  - {task: robosuite/pick_place_bread, algo: saycan, metric: success_rate}
  - {task: robosuite/pick_place_can, algo: saycan, metric: success_rate}
  - {task: robosuite/pick_place_can_bread, algo: saycan, metric: success_rate}
  - {task: robosuite/pick_place_cereal, algo: saycan, metric: success_rate}
  - {task: robosuite/pick_place_cereal_milk, algo: saycan, metric: success_rate}
  - {task: robosuite/pick_place_milk, algo: saycan, metric: success_rate}
  - {task: metaworld/disassemble, algo: saycan, metric: success_rate}
  - {task: kitchen/kettle, algo: saycan, metric: success_rate}
  - {task: kitchen/light_switch, algo: saycan, metric: success_rate}
  - {task: kitchen/microwave, algo: saycan, metric: success_rate}
  - {task: kitchen/ms10, algo: saycan, metric: success_rate}
  - {task: kitchen/ms3, algo: saycan, metric: success_rate}
  - {task: kitchen/ms4, algo: saycan, metric: success_rate}
  - {task: kitchen/ms5, algo: saycan, metric: success_rate}
  - {task: kitchen/ms7, algo: saycan, metric: success_rate}
  - {task: kitchen/slide_cabinet, algo: saycan, metric: success_rate}
  - {task: kitchen/top_left_burner, algo: saycan, metric: success_rate}
  - {task: obstructed/assembly, algo: saycan, metric: success_rate}
  - {task: obstructed/lift, algo: saycan, metric: success_rate}
  - {task: obstructed/push, algo: saycan, metric: success_rate}
  - {task: robosuite/door, algo: saycan, metric: stages_completed}
  - {task: robosuite/lift, algo: saycan, metric: stages_completed}
  - {task: robosuite/nut_assembly, algo: saycan, metric: stages_completed}
  - {task: robosuite/nut_assembly_round, algo: saycan, metric: stages_completed}
  - {task: robosuite/nut_assembly_square, algo: saycan, metric: stages_completed}
  - {task: robosuite/pick_place_bread, algo: saycan, metric: stages_completed}
  - {task: robosuite/pick_place_can, algo: saycan, metric: stages_completed}
  - {task: robosuite/pick_place_can_bread, algo: saycan, metric: stages_completed}
  - {task: robosuite/pick_place_cereal, algo: saycan, metric: stages_completed}
  - {task: robosuite/pick_place_cereal_milk, algo: saycan, metric: stages_completed}
  - {task: robosuite/pick_place_milk, algo: saycan, metric: stages_completed}
  - {task: metaworld/assembly, algo: saycan, metric: stages_completed}
  - {task: metaworld/bin_picking, algo: saycan, metric: stages_completed}
  - {task: metaworld/disassemble, algo: saycan, metric: stages_completed}
  - {task: metaworld/hammer, algo: saycan, metric: stages_completed}
  - {task: kitchen/kettle, algo: saycan, metric: stages_completed}
  - {task: kitchen/light_switch, algo: saycan, metric: stages_completed}
  - {task: kitchen/microwave, algo: saycan, metric: stages_completed}
  - {task: kitchen/ms10, algo: saycan, metric: stages_completed}
  - {task: kitchen/ms3, algo: saycan, metric: stages_completed}
  - {task: kitchen/ms4, algo: saycan, metric: stages_completed}
  - {task: kitchen/ms5, algo: saycan, metric: stages_completed}
  - {task: kitchen/ms7, algo: saycan, metric: stages_completed}
  - {task: kitchen/slide_cabinet, algo: saycan, metric: stages_completed}
  - {task: kitchen/top_left_burner, algo: saycan, metric: stages_completed}
  - {task: obstructed/assembly, algo: saycan, metric: stages_completed}
  - {task: obstructed/lift, algo: saycan, metric: stages_completed}
  - {task: obstructed/push, algo: saycan, metric: stages_completed}
