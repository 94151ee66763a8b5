# Pre-trained PSL policies chained through the Sequencing module (PSL appendix Table C.1,
# algos/psl_chain.py). Use with task.method=psl on a multi-stage task:
#   algo=psl_chain 'algo.stages=[<run of stage 1>,<run of stage 2>,...]'
name: psl_chain
stages: []             # one finished PSL run folder per stage of the plan, in the plan's order
frames_per_batch: 1
