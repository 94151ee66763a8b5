# Uniform random actions: the floor of every benchmark row.
name: random
frames_per_batch: 64
