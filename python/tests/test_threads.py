"""The GIL is released while C++ works, one plan runs at a time (Ipopt), and Ctrl-C stops a plan."""
import subprocess
import sys
import threading
import time

import regrasp
from conftest import SAFETY_NET_S, scene_path


def test_a_second_thread_runs_while_a_plan_runs(scenes):
    ticks, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.005)

    thread = threading.Thread(target=tick)
    thread.start()
    time.sleep(0.02)
    t0 = time.perf_counter()
    result = regrasp.plan(scenes["tunnel"], method="rmp", seed=1, time_limit=SAFETY_NET_S)
    t1 = time.perf_counter()
    stop.set()
    thread.join()
    assert result.solved
    during = [t for t in ticks if t0 < t < t1]
    # With the GIL held the ticking thread would not run at all until plan() returned.
    assert len(during) >= max(10, 0.2 * (t1 - t0) / 0.005), (len(during), t1 - t0)
    gaps = [b - a for a, b in zip(during, during[1:])]
    assert max(gaps) < 0.5 * (t1 - t0), "the ticking thread stalled for most of the plan"


def test_plans_in_two_threads_both_finish_and_match_a_plan_alone(scenes):
    alone = regrasp.plan(scenes["cage"], method="rmp", seed=1, time_limit=SAFETY_NET_S).plan.to_dict()
    out = {}

    def work(key):
        out[key] = regrasp.plan(scenes["cage"], method="rmp", seed=1, time_limit=SAFETY_NET_S)

    threads = [threading.Thread(target=work, args=(k,)) for k in ("a", "b")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for key in ("a", "b"):
        assert out[key].solved
        got = out[key].plan.to_dict()
        assert got["phases"] == alone["phases"], key


CTRL_C = """
import os, signal, sys, threading, time
import regrasp
scene = regrasp.Scene.load(sys.argv[1])
threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
t0 = time.monotonic()
try:
    r = regrasp.plan(scene, method="rndh", seed=1, time_limit=3600.0)
    print("returned", r.status, time.monotonic() - t0)
except KeyboardInterrupt:
    print("interrupted", time.monotonic() - t0)
"""


def test_ctrl_c_stops_a_plan_with_keyboard_interrupt():
    # RNDh rarely finds Tunnel's one precise regrasp spot: it would plan until the time limit.
    # Without the interrupt it would plan for an hour: "interrupted" is the verdict, not how soon
    # (no wall-time assertion; the subprocess timeout is only a safety net).
    out = subprocess.run([sys.executable, "-c", CTRL_C, str(scene_path("tunnel"))], capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    word = out.stdout.split()[0]
    assert word == "interrupted", out.stdout
