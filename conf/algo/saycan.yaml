# SayCan-style baseline (PSL appendix §E.4, algos/saycan.py): scripted skills over PSL's Plan and
# Sequencing modules. Use with task.method=psl task.obs=local_state plan.prompt=skills.
name: saycan
frames_per_batch: 64
gain: 0.6              # fraction of the remaining displacement asked for each step
reach_tolerance: 0.01   # m: the hand is at the object / over the target
grasp_depth: 0.01       # m below the object's estimated centre the fingers close
approach_steps: 12      # steps a skill's approach may take before it moves on
grip_steps: 8           # steps to close or open the gripper
lift_speed: 0.05        # m per step after grasping or releasing
place_clearance: 0.02   # m above the target at which the held object is released
push_speed: 0.03        # m per step while pushing or pulling
turn_speed: 0.3         # rad per step while turning
