import gc
import json
import os
import pickle
import runpy
import signal
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path

import pytest
import torch
from hydra import compose, initialize_config_dir

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
# Mesa's software renderer (llvmpipe, under MUJOCO_GL=egl) rasterises on worker threads; a fork of
# a process that has rendered has none, and its first render waits for them forever. Rendering on
# the calling thread keeps every fork below able to render (the images are the same).
os.environ.setdefault("LP_NUM_THREADS", "0")
# Mesa's shader disk cache writes from a thread of its own: a fork taken while that thread holds
# its queue's lock renders into a deadlock (seen: the PSL chaining test hung under `-n 1`).
os.environ.setdefault("MESA_SHADER_CACHE_DISABLE", "true")
# llvmpipe compiles every GL context's shaders through LLVM's optimisation passes: 2.4 s of a
# robosuite renderer's first 84x84 frame, 0.9 s without them (GALLIVM_PERF=nopt). The frames are
# bit-identical (robosuite, Meta-World, Kitchen, DMC); each draws ~20% slower, which the few
# frames of a test's run never pay back (a long run's thousands do: set here only).
os.environ.setdefault("GALLIVM_PERF", "nopt")

from bench.config import CONF_DIR

# Tests share the cores with each other (pytest -n): one thread each, and forked children (below)
# never inherit a running thread pool.
torch.set_num_threads(1)


def _preload_what_runs_import():
    """Every simulator and learner, imported once by the process that runs the tests: each
    forked CLI run (below) then starts with them loaded. What is loaded now lives as long as the
    process: out of the collector's sight, the collection after each test (free_simulators)
    walks what the test made, not every module (0.3 s -> ms)."""
    import algos
    import bench.train  # noqa: F401
    import tasks
    for family in tasks.FAMILIES:
        tasks.family_module(family)
    for algo in algos.ALGOS:
        algos.module(algo)
    gc.freeze()


def run_cli(module: str, *args, timeout=600, cwd=ROOT, fresh=False) -> subprocess.CompletedProcess:
    """`python -m module *args` as a user runs it: its exit code, stdout and stderr. It runs in a
    fork of this process, which has imported torch, TorchRL, Hydra and every simulator already:
    a fresh interpreter would spend ~4 s importing them for each of the suite's ~300 runs.
    `fresh`: a new interpreter all the same, for a command that runs torch on several threads
    (libgomp is not fork-safe: a pool the worker already started can hang the fork's)."""
    if fresh or Path(cwd) != ROOT:
        return _run_interpreter(module, args, timeout, cwd)
    return ForkedCli(module, *args).wait(timeout)


class Forked:
    """`child()` (returning an exit code) run in a fork of this process: `poll()`,
    `send_signal()`, `wait()`. What it raises is printed, and its exit code is then 1."""

    def __init__(self, child):
        self.returncode = None
        self.pid = os.fork()
        if self.pid == 0:   # the child: never returns into pytest
            code = 1
            try:
                code = child()
            except BaseException:  # noqa: BLE001 - what an interpreter prints for an uncaught one
                traceback.print_exc()
            finally:
                sys.stdout.flush()
                sys.stderr.flush()
                os._exit(code)

    def poll(self) -> int | None:
        if self.returncode is None:
            done, status = os.waitpid(self.pid, os.WNOHANG)
            if done:
                self.returncode = os.waitstatus_to_exitcode(status)
        return self.returncode

    def send_signal(self, number: int) -> None:
        if self.poll() is None:
            os.kill(self.pid, number)

    def wait(self, timeout: float = 600) -> int:
        deadline = time.monotonic() + timeout
        while self.poll() is None:
            if time.monotonic() > deadline:
                os.kill(self.pid, signal.SIGKILL)
                os.waitpid(self.pid, 0)
                raise subprocess.TimeoutExpired(str(self.pid), timeout)
            time.sleep(0.01)
        return self.returncode


class ForkedCli(Forked):
    """`python -m module *args` started in a fork (see run_cli), for a test that acts on it while
    it runs (kills it); `wait()` gives its exit code, stdout and stderr."""

    def __init__(self, module: str, *args):
        self.args = [module, *args]
        # closed by wait(): the output outlives this call
        self._out, self._err = tempfile.TemporaryFile(), tempfile.TemporaryFile()  # noqa: SIM115
        super().__init__(self._run)

    def _run(self) -> int:
        os.dup2(self._out.fileno(), 1)
        os.dup2(self._err.fileno(), 2)
        sys.stdout = open(1, "w", buffering=1, closefd=False)  # noqa: SIM115
        sys.stderr = open(2, "w", buffering=1, closefd=False)  # noqa: SIM115
        signal.signal(signal.SIGINT, signal.default_int_handler)
        os.environ["HYDRA_FULL_ERROR"] = "0"
        sys.argv = list(self.args)
        try:
            runpy.run_module(self.args[0], run_name="__main__", alter_sys=True)
        except SystemExit as exit_:
            if isinstance(exit_.code, str):
                print(exit_.code, file=sys.stderr)
            return exit_.code if isinstance(exit_.code, int) else (exit_.code is not None)
        return 0

    def wait(self, timeout: float = 600) -> subprocess.CompletedProcess:
        try:
            super().wait(timeout)
        except subprocess.TimeoutExpired:
            raise subprocess.TimeoutExpired(self.args, timeout) from None
        outputs = []
        for stream in (self._out, self._err):
            stream.seek(0)
            outputs.append(stream.read().decode(errors="replace"))
            stream.close()
        return subprocess.CompletedProcess(self.args, self.returncode, *outputs)


def saved_after_evaluations(run: Path, evaluations: int) -> bool:
    """`evaluations` evaluations after step 0 are in the run's eval.csv and the checkpoint
    written after the last of them is on disk: a kill now resumes from that checkpoint."""
    from bench.record import CHECKPOINT
    eval_csv, saved = run / "eval.csv", run / CHECKPOINT
    return eval_csv.exists() and len(eval_csv.read_text().splitlines()) >= evaluations + 2 \
        and saved.stat().st_mtime_ns > eval_csv.stat().st_mtime_ns


def in_fork(function, *args, timeout=600):
    """`function(*args)` run in a fork of this process, which frees whatever it leaves (envs,
    renderers); its return value comes back pickled, its exception as a failure of the test."""
    with tempfile.NamedTemporaryFile(suffix=".pkl") as result:
        def child() -> int:
            Path(result.name).write_bytes(pickle.dumps(function(*args)))
            return 0
        try:
            Forked(child).wait(timeout)
        except subprocess.TimeoutExpired:
            pytest.fail(f"{function.__name__} ran past {timeout} s in its fork")
        data = Path(result.name).read_bytes()
    if not data:
        pytest.fail(f"{function.__name__} raised in its fork (its traceback is in the output)")
    return pickle.loads(data)


# ------------------------------------------------------------------ tests in forks of their own
def pytest_configure(config):
    # pytest-xdist's controller (-n N, N > 0) runs no test: its 6-7 s of imports would come
    # before the workers even start
    if not config.getoption("numprocesses", None) or hasattr(config, "workerinput"):
        _preload_what_runs_import()
    config.addinivalue_line("markers", "forked: run each test in a fork of the test process, so "
                                       "that what it leaks dies with the fork")
    config.addinivalue_line("markers", "slow: among the longest tests (~20 s and more); they "
                                       "start first")
    config.addinivalue_line("markers", "extended: beyond `make test` (every smoke pair, every "
                                       "resume test and the fast checks): `make test-extended` "
                                       "runs these, and CI runs both")


def pytest_collection_finish(session):
    """What collection built (the test modules, their parameters, the spec builds they decide
    pairs from) lives as long as the session: out of the collector's sight too, or each test's
    collection walks it (~90 ms, ~500 times a suite)."""
    gc.collect()
    gc.freeze()


def pytest_collection_modifyitems(config, items):
    """The longest tests first. pytest-xdist hands tests out in collection order (one at a time:
    the Makefile's --maxschedchunk=1), so they spread over the workers from the start instead of
    one of them ending the suite alone while the other cores idle."""
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)   # stable: else as is


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_protocol(item, nextitem):
    """A `forked` test runs (setup, call, teardown) in a child; its reports come back through
    pytest's own report serialisation (the one pytest-xdist uses). pytest-forked does this too,
    but its 1.7.5 fails every test under pytest 9."""
    if item.get_closest_marker("forked") is None:
        return None
    from _pytest.runner import runtestprotocol
    hook = item.config.hook
    item.ihook.pytest_runtest_logstart(nodeid=item.nodeid, location=item.location)
    with tempfile.NamedTemporaryFile("w+", suffix=".json") as results:
        pid = os.fork()
        if pid == 0:
            code = 0
            try:
                reports = runtestprotocol(item, nextitem=nextitem, log=False)
                Path(results.name).write_text(json.dumps(
                    [hook.pytest_report_to_serializable(config=item.config, report=r)
                     for r in reports]))
            except BaseException:  # noqa: BLE001 - reported by the parent as a crash
                traceback.print_exc()
                code = 1
            finally:
                os._exit(code)
        _, status = os.waitpid(pid, 0)
        text = Path(results.name).read_text()
    if text:
        reports = [hook.pytest_report_from_serializable(config=item.config, data=data)
                   for data in json.loads(text)]
    else:   # the child died before it could report (a crash, a kill)
        from _pytest.reports import TestReport
        call = pytest.CallInfo.from_call(
            lambda: pytest.fail(f"the forked test process ended with status {status}",
                                pytrace=False), "call")
        reports = [TestReport.from_item_and_call(item, call)]
    for report in reports:
        item.ihook.pytest_runtest_logreport(report=report)
    item.ihook.pytest_runtest_logfinish(nodeid=item.nodeid, location=item.location)
    return True


def _run_interpreter(module, args, timeout, cwd) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "HYDRA_FULL_ERROR": "0"}
    return subprocess.run([sys.executable, "-m", module, *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout, check=False)


def compose_cfg(*overrides):
    with initialize_config_dir(str(CONF_DIR), version_base="1.3"):
        return compose("config", overrides=list(overrides))


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture(autouse=True)
def free_simulators():
    """Envs hold their simulators and renderers in reference cycles, which Python's collector
    frees only when Python objects pile up: collect after each test, so memory stays flat."""
    yield
    gc.collect()
