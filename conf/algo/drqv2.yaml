# DrQ-v2 (Yarats et al. 2021), the official code's cfgs/config.yaml and task presets.
name: drqv2
lr: 1.0e-4
feature_dim: 50
hidden_dim: 1024
# batch, n-step and schedule: the task's official preset (task.drqv2, conf/task/dmc/) if it has
# one, else the official defaults
batch_size: ${oc.select:task.drqv2.batch_size,256}
nstep: ${oc.select:task.drqv2.nstep,3}
gamma: 0.99
critic_target_tau: 0.01
update_every_steps: 2
num_seed_frames: 4000         # frames: no updates before 4000 / action_repeat agent steps
num_expl_steps: 2000          # agent steps of uniform random actions
stddev_clip: 0.3
# The official presets: easy linear(1.0,0.1,100000), medium linear(1.0,0.1,500000), hard
# linear(1.0,0.1,2000000). As in the official code the schedule is read at the agent step
# (global_step), not the frame count.
stddev_schedule: ${oc.select:task.drqv2.stddev_schedule,"linear(1.0,0.1,100000)"}
buffer_size: 1000000          # transitions; frames on disk under <run>/replay
# episodes: the official loader (a completed episode, then a step with n steps ahead in it);
# steps: any stored step, the episode in progress included, n-step cut at episode ends
sampling: episodes
augment_pad: 4
frame_stack: ${oc.select:task.frame_stack,3}
action_repeat: ${oc.select:task.action_repeat,1}
# the update's autocast: auto (bf16 where the CPU or GPU has bf16 kernels, else fp32) | bf16 |
# fp32 (the official code's)
precision: auto
device: auto                  # auto: cuda if available, else cpu
replay_dir: .                 # used only when the runner gives no run directory
