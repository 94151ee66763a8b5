# Also write TensorBoard event files into the run folder (pip install -e '.[tensorboard]').
name: tensorboard
