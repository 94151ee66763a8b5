# make demo: create .venv, install the pinned stack, train the default job (UR10 reach on the
#            thesis's protocol, DQN, budget=cpu), print its leaderboard row and write its plot.
# make test: create .venv, install the pinned stack, lint (ruff), run the fast tier of the test suite
#            (every task x algo smoke pair, every resume test, the quick checks; smoke budgets).
# make test-extended: the rest of the suite (tests marked `extended`); CI runs both.
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
# the extras installed into .venv; CI adds the engines and trackers its tests run
# (.ci/run: make test EXTRAS=dev,bench,ray,slurm,wandb,tensorboard)
EXTRAS ?= dev,bench
comma := ,
STAMP := $(VENV)/.installed-$(subst $(comma),-,$(EXTRAS))
DEMO_RUNS := results/runs/demo
# ur10/reach: the held-out variant of the demo (a new target every episode)
DEMO_TASK ?= ur10/reach_fixed
# pytest-xdist workers (auto: one per core)
TEST_JOBS ?= auto

.PHONY: demo test test-extended install reproduce leaderboard plots clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[$(EXTRAS)]'
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	MUJOCO_GL=egl $(PY) -m bench.train task=$(DEMO_TASK)
	$(PY) -m bench.leaderboard --records $(DEMO_RUNS) --out $(DEMO_RUNS)/leaderboard.csv --show $(DEMO_TASK)/dqn
	$(PY) -m bench.plots --records $(DEMO_RUNS) --out plots

# --durations=25: each run, CI's included, lists its 25 slowest tests (where the minutes go)
test: $(STAMP)
	$(VENV)/bin/ruff check .
	MUJOCO_GL=egl $(PY) -m pytest -n $(TEST_JOBS) --maxschedchunk=1 --durations=25 -m "not extended"

test-extended: $(STAMP)
	MUJOCO_GL=egl $(PY) -m pytest -n $(TEST_JOBS) --maxschedchunk=1 --durations=25 -m extended

# Regenerate every committed result from the committed records (no training).
leaderboard: $(STAMP)
	$(PY) -m bench.leaderboard
plots: $(STAMP)
	$(PY) -m bench.plots

# Re-run the UR10 Tab. 4-5 reproduction on both cores (~see README for its wall time).
reproduce: $(STAMP)
	$(PY) -m bench.reproduce experiment=ur10_tab4_5 hydra/launcher=local

clean:
	rm -rf $(DEMO_RUNS) plots/demo
