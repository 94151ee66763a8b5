# What every manipulation suite's task shares (tasks/manipulation.py); a family's base.yaml sets
# its cameras and horizon. Not a task itself.
method: e2e                  # e2e: the learner acts on the whole task | psl: Plan-Seq-Learn (tasks/psl/env.py)
obs: state                   # state | wrist | fixed | wrist+fixed (84x84 RGB, wrist first) | local_state (psl)
image_size: 84
render: fast                 # fast | default (tasks/render.py); train and evaluate under one profile
depth: false                 # metric depth (m) of every fixed camera, with intrinsics and pose
segmentation: false          # per-body instance ids of every fixed camera (env.body_names)
object_obs: false            # append object_poses (privileged) to observation / proprio
frame_stack: 3               # pixel modes: frames stacked on channels (DrQ-v2)
action_repeat: 1             # control steps per agent step (PSL: 1 for PSL, 2 best for E2E, §D.3.2)
terminate_on_success: false
metrics: [stages_done]
metric_goals: {success_rate: max, return_mean: max, stages_done: max}
final_metric: success_rate
max_episode_steps: ${task.horizon}   # agent steps the evaluation rollout allows; the env truncates at the horizon
# Plan-Seq-Learn's settings, from the top-level groups (conf/config.yaml), so that the task env sees them.
plan: ${plan}
seq: ${seq}
psl: ${psl}
