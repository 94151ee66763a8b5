# @package _global_
# PSL appendix Table C.1: chaining pre-trained policies through the Sequencing module. First PSL
# (DrQ-v2, the paper's settings as psl_tab_c2_paper) trains one policy per Kitchen single-stage
# task with the wrist view, the fixed view and both; then K-MS-3/4/5 are evaluated with those
# policies chained (algo=psl_chain: the policy of each stage's task acts in that stage, nothing is
# trained), 10 episodes per seed. The paper: every input solves the single task, only the wrist
# view chains (1.0 on MS-3/4/5; fixed and wrist+fixed 0.0). The plans' stages (conf/psl/plans/
# kitchen.yaml) give the runs: MS-3 kettle, light switch, burner; MS-4 microwave first; MS-5 the
# slide cabinet last. Pixels only, GPU work (the 15 training runs x 3 seeds are 1M DrQ-v2 steps
# each; one update takes 0.32 s on 2 CPU cores). Run it with
#   python -m bench.reproduce experiment=psl_chaining hydra/launcher=slurm
defaults:
  - override /budget: paper

name: psl_chaining
algo:
  stddev_schedule: linear(1.0,0.1,500000)
  buffer_size: 750000

hydra:
  sweeper:
    params:
      seed: 0,1,2

sweeps:
  - {task: "kitchen/microwave,kitchen/kettle,kitchen/light_switch,kitchen/top_left_burner,kitchen/slide_cabinet",
     task.method: psl, task.obs: "wrist,fixed,wrist+fixed", algo: drqv2}
  - {task: kitchen/ms3, task.method: psl, task.obs: "wrist,fixed,wrist+fixed", algo: psl_chain,
     budget.total_steps: 1, budget.eval_every: 1, budget.eval_episodes: 10,
     algo.stages: ['results/runs/psl_chaining/kitchen/kettle/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}', 'results/runs/psl_chaining/kitchen/light_switch/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}', 'results/runs/psl_chaining/kitchen/top_left_burner/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}']}
  - {task: kitchen/ms4, task.method: psl, task.obs: "wrist,fixed,wrist+fixed", algo: psl_chain,
     budget.total_steps: 1, budget.eval_every: 1, budget.eval_episodes: 10,
     algo.stages: ['results/runs/psl_chaining/kitchen/microwave/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}', 'results/runs/psl_chaining/kitchen/kettle/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}', 'results/runs/psl_chaining/kitchen/light_switch/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}', 'results/runs/psl_chaining/kitchen/top_left_burner/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}']}
  - {task: kitchen/ms5, task.method: psl, task.obs: "wrist,fixed,wrist+fixed", algo: psl_chain,
     budget.total_steps: 1, budget.eval_every: 1, budget.eval_episodes: 10,
     algo.stages: ['results/runs/psl_chaining/kitchen/microwave/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}', 'results/runs/psl_chaining/kitchen/kettle/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}', 'results/runs/psl_chaining/kitchen/light_switch/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}', 'results/runs/psl_chaining/kitchen/top_left_burner/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}', 'results/runs/psl_chaining/kitchen/slide_cabinet/drqv2/task.method=psl,task.obs=${task.obs}/seed_${seed}']}

table:
  - {task: kitchen/microwave, algo: drqv2, variant: {task.obs: wrist}, label: PSL-Wrist, metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Wrist, task: K-Single-Task, metric: success_rate}}
  - {task: kitchen/ms3, algo: psl_chain, variant: {task.obs: wrist}, label: "PSL-Wrist (chained)", metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Wrist, task: K-MS-3, metric: success_rate}}
  - {task: kitchen/ms4, algo: psl_chain, variant: {task.obs: wrist}, label: "PSL-Wrist (chained)", metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Wrist, task: K-MS-4, metric: success_rate}}
  - {task: kitchen/ms5, algo: psl_chain, variant: {task.obs: wrist}, label: "PSL-Wrist (chained)", metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Wrist, task: K-MS-5, metric: success_rate}}
  - {task: kitchen/microwave, algo: drqv2, variant: {task.obs: fixed}, label: PSL-Fixed, metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Fixed, task: K-Single-Task, metric: success_rate}}
  - {task: kitchen/ms3, algo: psl_chain, variant: {task.obs: fixed}, label: "PSL-Fixed (chained)", metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Fixed, task: K-MS-3, metric: success_rate}}
  - {task: kitchen/ms4, algo: psl_chain, variant: {task.obs: fixed}, label: "PSL-Fixed (chained)", metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Fixed, task: K-MS-4, metric: success_rate}}
  - {task: kitchen/ms5, algo: psl_chain, variant: {task.obs: fixed}, label: "PSL-Fixed (chained)", metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Fixed, task: K-MS-5, metric: success_rate}}
  - {task: kitchen/microwave, algo: drqv2, variant: {task.obs: wrist+fixed}, label: PSL-Wrist+Fixed, metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Wrist+Fixed, task: K-Single-Task, metric: success_rate}}
  - {task: kitchen/ms3, algo: psl_chain, variant: {task.obs: wrist+fixed}, label: "PSL-Wrist+Fixed (chained)", metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Wrist+Fixed, task: K-MS-3, metric: success_rate}}
  - {task: kitchen/ms4, algo: psl_chain, variant: {task.obs: wrist+fixed}, label: "PSL-Wrist+Fixed (chained)", metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Wrist+Fixed, task: K-MS-4, metric: success_rate}}
  - {task: kitchen/ms5, algo: psl_chain, variant: {task.obs: wrist+fixed}, label: "PSL-Wrist+Fixed (chained)", metric: success_rate,
     paper: {source: psl_appendix, table: C.1, method: PSL-Wrist+Fixed, task: K-MS-5, metric: success_rate}}
