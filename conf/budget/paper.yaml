# Budget 'paper': steps and evaluation cadence come from the task's own `budgets.paper` block (each
# source paper sets its own step counts); it never changes an algorithm's hyperparameters.
name: paper
total_steps: ${task.budgets.paper.total_steps}
eval_every: ${task.budgets.paper.eval_every}
eval_episodes: ${task.budgets.paper.eval_episodes}
train_log_every: ${task.budgets.paper.train_log_every}
