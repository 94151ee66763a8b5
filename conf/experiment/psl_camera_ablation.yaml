# @package _global_
# PSL appendix Fig. C.1: PSL on RS-Can (robosuite/pick_place_can) with the wrist camera, the fixed
# camera, and both, at the paper's settings (DrQ-v2 on 84x84 images, action repeat 1, the "medium"
# schedule, a 750k replay, 25 learner steps per stage; budget=paper, 3 seeds). The paper: wrist
# converges 4x faster than fixed and 3x faster than wrist+fixed, in trials; here trials to
# converge is the first evaluation at success >= 0.9 (bench.stats.CONVERGED), one row per input,
# and the ratio is theirs. Pixels only: a camera ablation has no state-learner version. GPU work
# (one DrQ-v2 update takes 0.32 s on 2 CPU cores; no GPU rate measured yet). Run it with
#   python -m bench.reproduce experiment=psl_camera_ablation hydra/launcher=slurm
#   python -m bench.reproduce experiment=psl_camera_ablation budget=smoke
defaults:
  - override /budget: paper

name: psl_camera_ablation
task:
  method: psl
algo:
  stddev_schedule: linear(1.0,0.1,500000)
  buffer_size: 750000

hydra:
  sweeper:
    params:
      task: robosuite/pick_place_can
      task.obs: wrist,fixed,wrist+fixed
      algo: drqv2
      seed: 0,1,2

table:
  - {task: robosuite/pick_place_can, algo: drqv2, variant: {task.obs: wrist}, label: "PSL-Wrist",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/pick_place_can, algo: drqv2, variant: {task.obs: fixed}, label: "PSL-Fixed",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/pick_place_can, algo: drqv2, variant: {task.obs: wrist+fixed},
     label: "PSL-Wrist+Fixed", metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/pick_place_can, algo: drqv2, variant: {task.obs: wrist}, label: "PSL-Wrist",
     metric: success_rate}
  - {task: robosuite/pick_place_can, algo: drqv2, variant: {task.obs: fixed}, label: "PSL-Fixed",
     metric: success_rate}
  - {task: robosuite/pick_place_can, algo: drqv2, variant: {task.obs: wrist+fixed},
     label: "PSL-Wrist+Fixed", metric: success_rate}
