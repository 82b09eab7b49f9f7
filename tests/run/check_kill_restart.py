#!/usr/bin/python3
"""Faults through the real drum_kokkos (issue 10 item 2, docs/run.md).

1. A short 2D santos run (32 cells) to the end: the reference.
2. The same run killed with SIGKILL at a random moment (seeded) after its
   first checkpoint past t = 0, then `--restart DIR --out DIR`: the final
   checkpoint.h5 fields (alpha, u_x, u_y, p) equal the reference bit for
   bit, and so do steps.csv and timeseries.csv (the restart trims the rows
   past the checkpoint and the clocks fire at the same steps).
3. The same run sent SIGTERM after its first checkpoint: status 0, one line
   saying it was interrupted, summary "interrupted ...", a checkpoint at
   the step the summary names; restarted to the end with `--restart DIR`
   alone (the scene recorded in the checkpoint) it equals the reference; a
   different grid on top of it is refused with status 2.
4. An output that cannot be written mid-run (a folder squatting on the
   name of the third snapshot): status 4, one line naming the file, and the
   files written before it (snapshots 0 and 1, the checkpoint) intact.
"""
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

EXE = os.environ["DRUM_KOKKOS"]
ENV = dict(os.environ, OMPI_MCA_ess_singleton_isolated="1")
ARGS = ["--omega", "1.45", "--fill", "0.314", "--cells", "32", "--time", "0.8", "--quiet",
        "--set", "output.checkpoint_interval=0.1", "--set", "output.snapshot_interval=0.2",
        "--set", "output.picture_interval=10"]
FIELDS = ["alpha", "u_x", "u_y", "p"]
from run_checks import expect, failures, ours  # noqa: E402 (tests/run/run_checks.py)


def run(out, *extra):
    return subprocess.run([EXE, *ARGS, "--out", out, *extra], capture_output=True, text=True, env=ENV, timeout=600)


def checkpoint_step(out):
    """The step of out/checkpoint.h5, or -1 while there is none (it appears by rename: never half-written)."""
    path = os.path.join(out, "checkpoint.h5")
    if not os.path.exists(path):
        return -1
    try:
        with h5py.File(path, "r") as f:
            return int(f.attrs["step"])
    except OSError:  # replaced between the exists() and the open
        return -1


def start_and_wait(out):
    """Starts a run and waits for its first checkpoint past t = 0."""
    p = subprocess.Popen([EXE, *ARGS, "--out", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=ENV)
    t0 = time.time()
    while checkpoint_step(out) < 1 and p.poll() is None and time.time() - t0 < 300:
        time.sleep(0.01)
    return p


def fields(out):
    with h5py.File(os.path.join(out, "checkpoint.h5"), "r") as f:
        return {k: f[k][...] for k in FIELDS}, int(f.attrs["step"]), float(f.attrs["time"])


def same_run(ref, out, what):
    a, sa, ta = fields(ref)
    b, sb, tb = fields(out)
    expect(sa == sb and ta == tb, f"{what}: final step/t {sb}/{tb} vs reference {sa}/{ta}")
    for k in FIELDS:
        expect(a[k].shape == b[k].shape and np.array_equal(a[k], b[k]),
               f"{what}: {k} differs from the reference (max diff "
               f"{np.max(np.abs(a[k] - b[k])) if a[k].shape == b[k].shape else 'shape'})")
    for name in ("steps.csv", "timeseries.csv"):
        ta_, tb_ = open(os.path.join(ref, name)).read(), open(os.path.join(out, name)).read()
        expect(ta_ == tb_, f"{what}: {name} differs from the reference")


with tempfile.TemporaryDirectory() as tmp:
    ref = os.path.join(tmp, "ref")
    r = run(ref)
    expect(r.returncode == 0, f"reference run status {r.returncode}: {r.stderr}")
    s = json.load(open(os.path.join(ref, "summary.json")))
    expect(s["status"] == "completed" and s["sim_time"] >= 0.8, f"reference summary {s['status']} {s['sim_time']}")
    steps_total = s["steps"]
    expect(steps_total > 20, f"reference took only {steps_total} steps")
    # A checkpoint must not hold the state of the last good step only at the end.
    expect(fields(ref)[1] == steps_total, "final checkpoint is not at the last step")

    # 2. SIGKILL at a random moment after the first checkpoint.
    rng = random.Random(20261213)
    killed = os.path.join(tmp, "killed")
    p = start_and_wait(killed)
    time.sleep(rng.uniform(0.0, 0.5 * s["wall_time"]))  # well before its end, even under load
    p.send_signal(signal.SIGKILL)
    p.wait()
    k_step = checkpoint_step(killed)
    print(f"SIGKILL: checkpoint at step {k_step} of {steps_total}")
    expect(p.returncode == -signal.SIGKILL, f"killed run ended by itself (status {p.returncode})")
    expect(1 <= k_step < steps_total, f"killed run's checkpoint step {k_step} not inside the run")
    # Whatever the kill interrupted, the named files are complete (a write in
    # flight is only ever a *.tmp.<pid> file).
    for n in sorted(os.listdir(os.path.join(killed, "fields"))):
        if n.endswith(".h5"):
            with h5py.File(os.path.join(killed, "fields", n), "r") as f:
                expect(f["alpha"].shape == (1, 32, 32), f"killed run: {n} incomplete")
    rows = [l.split(",") for l in open(os.path.join(killed, "steps.csv")).read().splitlines()]
    expect(all(len(r) == len(rows[0]) for r in rows), "killed run: steps.csv has a torn row")
    r = run(killed, "--restart", killed)
    expect(r.returncode == 0, f"restart after SIGKILL status {r.returncode}: {r.stderr}")
    same_run(ref, killed, "SIGKILL + restart")
    s2 = json.load(open(os.path.join(killed, "summary.json")))
    expect(s2["steps"] == steps_total, f"restarted summary steps {s2['steps']} vs {steps_total}")
    expect(s2["poisson"]["iterations_max"] == s["poisson"]["iterations_max"] and
           s2["viscous"]["iterations_mean"] == s["viscous"]["iterations_mean"],
           "restarted summary's solver statistics differ from the reference")

    # 3. SIGTERM: checkpoint, summary, clean exit; then the restart ends like the reference.
    term = os.path.join(tmp, "term")
    p = start_and_wait(term)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=300)
    expect(p.returncode == 0, f"SIGTERM: status {p.returncode}: {err}")
    expect(len(ours(err)) == 1 and "interrupted by SIGTERM" in err, f"SIGTERM message: {err!r}")
    st = json.load(open(os.path.join(term, "summary.json")))
    expect(st["status"].startswith("interrupted by SIGTERM"), f"SIGTERM summary status {st['status']!r}")
    _, t_step, t_time = fields(term)
    expect(t_step == st["steps"] and t_time == st["sim_time"] and t_time < 0.8,
           f"SIGTERM checkpoint step/t {t_step}/{t_time} vs summary {st['steps']}/{st['sim_time']}")
    # Into a new folder: the run goes on from the checkpoint; that folder
    # holds the rest of the run (its steps.csv starts after the checkpoint).
    fresh = os.path.join(tmp, "term_new")
    r = run(fresh, "--restart", term)
    expect(r.returncode == 0, f"restart into a new folder status {r.returncode}: {r.stderr}")
    a, b = fields(ref), fields(fresh)
    expect(all(np.array_equal(a[0][k], b[0][k]) for k in FIELDS), "restart into a new folder differs from the reference")
    first = open(os.path.join(fresh, "steps.csv")).read().splitlines()[1].split(",")[0]
    expect(int(float(first)) == t_step + 1, f"new folder's steps.csv starts at step {first}, not {t_step + 1}")
    # `--restart DIR` alone: the checkpoint's recorded scene (end time and
    # output clocks included) and DIR as the output folder.
    r = subprocess.run([EXE, "--restart", term, "--quiet"], capture_output=True, text=True, env=ENV, timeout=600)
    expect(r.returncode == 0, f"restart after SIGTERM (--restart alone) status {r.returncode}: {r.stderr}")
    same_run(ref, term, "SIGTERM + --restart alone")
    # Physics on top of the recorded scene that differ from the checkpoint's: refused, nothing run.
    r = subprocess.run([EXE, "--restart", term, "--cells", "48", "--time", "1"], capture_output=True, text=True,
                       env=ENV, timeout=600)
    expect(r.returncode == 2 and len(ours(r.stderr)) == 1 and "32x32x1" in r.stderr,
           f"restart with another grid: status {r.returncode}: {r.stderr!r}")

    # 4. An unwritable output mid-run.
    blocked = os.path.join(tmp, "blocked")
    os.makedirs(os.path.join(blocked, "fields", "snap_00002.h5"))
    r = run(blocked)
    expect(r.returncode == 4, f"unwritable snapshot: status {r.returncode}")
    expect(len(ours(r.stderr)) == 1 and "snap_00002.h5" in r.stderr,
           f"unwritable snapshot message: {r.stderr!r}")
    for n in ("snap_00000.h5", "snap_00001.h5"):
        with h5py.File(os.path.join(blocked, "fields", n), "r") as f:
            expect(f["alpha"].shape == (1, 32, 32), f"{n} damaged")
    expect(checkpoint_step(blocked) >= 1, "checkpoint before the failed write is missing")

print(f"{0 if failures else 1} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
