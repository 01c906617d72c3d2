"""Ctrl-C stops a long plan_many between chunks with KeyboardInterrupt, and the GIL is released
while it plans (another Python thread runs meanwhile)."""

import signal
import subprocess
import sys
import threading
import time

import numpy as np

import geotraj
from conftest import PAPER_GOAL, PAPER_START

LONG_BATCH = f"""
import numpy as np, geotraj, sys
robot = geotraj.Robot.builtin("rs06l")
starts = np.tile({PAPER_START!r}, (200000, 1))
goals = np.tile({PAPER_GOAL!r}, (200000, 1))
print("started", flush=True)
try:
    geotraj.plan_many(robot, starts, goals, rate=10.0)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    sys.exit(3)
print("finished", flush=True)
"""


def test_ctrl_c_interrupts_plan_many():
    proc = subprocess.Popen(
        [sys.executable, "-c", LONG_BATCH], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    assert proc.stdout.readline().strip() == "started"
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 3, (out, err)
    assert out.strip() == "interrupted", (out, err)


def test_planning_releases_the_gil(rs06l):
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.001)

    worker = threading.Thread(target=count)
    worker.start()
    try:
        before = len(ticks)
        t0 = time.perf_counter()
        plan = rs06l.plan(PAPER_START, PAPER_GOAL, rate=20000.0)
        seconds = time.perf_counter() - t0
        during = len(ticks) - before
    finally:
        stop.set()
        worker.join()
    assert len(plan) == 100001
    # One call into Rust that holds the GIL would let the counting thread run not at all; with
    # the GIL released it ticks about once a millisecond throughout.
    assert seconds > 0.05, "the plan is long enough to tell"
    assert during > 10, (during, seconds)
