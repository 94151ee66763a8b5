# @package _global_
# UR10 hexagon assembly (ur10_space_assembly_thesis §4.6.2, Fig. 4-17): six balls picked and
# placed one by one at a hexagon's vertices, on the thesis's joint grid, one fixed layout per seed
# (its pick-and-place protocol). Tabular Q-learning vs DQN beside the random floor, 5 seeds.
# The thesis shows the assembly in a picture and prints no number: the table sets ours against
# the grid's own optimum (the fewest actions for all twelve stages, per ball) and against our
# pick-and-place DQN (ur10_tab4_5), one ball's worth. Run it with
#   python -m bench.reproduce experiment=ur10_hexagon hydra/launcher=local
# (15 runs of 200k steps; on this 2-core machine ~1 h: DQN ~15 min a seed, Q-learning ~4 min).
# A Q-table has no place in continuous control: the bars are SAC's alone.
defaults:
  - override /budget: cpu

name: ur10_hexagon

# The bars, beyond the thesis: SAC on continuous control of all six joints, 3 seeds of 40k steps
# (~15 min a seed on one core).
sweeps:
  - {task: ur10/hexagon, algo: "random,qlearning,dqn", seed: "0,1,2,3,4"}
  - {task: ur10/hexagon_bars, algo: sac, seed: "0,1,2"}

table:
  - {task: ur10/hexagon, algo: random, metric: balls_placed,
     note: "the thesis prints no number for the assembly (Fig. 4-17 is a picture)"}
  - {task: ur10/hexagon, algo: qlearning, metric: balls_placed}
  - {task: ur10/hexagon, algo: dqn, metric: balls_placed}
  - {task: ur10/hexagon, algo: qlearning, metric: success_rate}
  - {task: ur10/hexagon, algo: dqn, metric: success_rate}
  - {task: ur10/hexagon, algo: qlearning, metric: steps_per_ball}
  - {task: ur10/hexagon, algo: dqn, metric: steps_per_ball,
     note: "against the grid's optimum, optimal_steps / 6"}
  - {task: ur10/hexagon, algo: dqn, label: grid optimum (per ball = /6), metric: optimal_steps}
  - {task: ur10/hexagon, algo: dqn, metric: steps_to_complete}
  - {task: ur10/hexagon, algo: dqn, metric: shape_error,
     note: "m, placed balls to the true vertices; the grid cannot place a ball nearer than 4.4 cm to some vertex"}
  - {experiment: ur10_tab4_5, task: ur10/pick_place_fixed, algo: dqn, label: "DQN, one ball (pick_place_fixed)",
     metric: steps_to_complete}
  - {task: ur10/hexagon_bars, algo: sac, label: "SAC, bars (6 joints, heading within 10 deg)",
     metric: bars_placed}
  - {task: ur10/hexagon_bars, algo: sac, label: "SAC, bars (6 joints, heading within 10 deg)",
     metric: stages_done, note: "picks and places: a pick is a stage"}
