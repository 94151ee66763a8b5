# Budget 'cpu': steps and evaluation cadence come from the task's own `budgets.cpu` block (each
# source paper sets its own step counts); it never changes an algorithm's hyperparameters.
name: cpu
total_steps: ${task.budgets.cpu.total_steps}
eval_every: ${task.budgets.cpu.eval_every}
eval_episodes: ${task.budgets.cpu.eval_episodes}
train_log_every: ${task.budgets.cpu.train_log_every}
