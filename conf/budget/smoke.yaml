# Budget 'smoke': steps and evaluation cadence come from the task's own `budgets.smoke` block (each
# source paper sets its own step counts); it never changes an algorithm's hyperparameters.
name: smoke
total_steps: ${task.budgets.smoke.total_steps}
eval_every: ${task.budgets.smoke.eval_every}
eval_episodes: ${task.budgets.smoke.eval_episodes}
train_log_every: ${task.budgets.smoke.train_log_every}
