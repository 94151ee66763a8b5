# The run record (eval.csv, train.csv) only.
name: csv
