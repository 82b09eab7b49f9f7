#!/usr/bin/python3
"""A restarted run keeps the angle tracker's figures (issue 6, docs/diagnostics.md).

For two short 2D runs at 16 cells -- santos at 1.45 rad/s for 5 s and
balmforth at 0.4 rad/s for 8 s (the slumping oscillation the tracker
detects: theta_start, theta_stop, period; santos rolls, and its
window figures angle and std are what it checks) --
1. the uninterrupted run is the reference;
2. the same run stopped by SIGTERM once its checkpoint has passed half the
   reference's steps, then `--restart DIR --out DIR` to the end: the summary
   figures of the tracker (angle_deg, angle_std_deg, steady, theta_start_deg,
   theta_stop_deg, period, regime) equal the reference bit for bit (the
   restart is bitwise and the tracker replays timeseries.csv), and the
   reference holds non-trivial values (window figures in both, an
   oscillation in balmforth), so
   a tracker restarted empty would fail (its window would start at the
   restart);
3. a restart of the finished run (nothing left to run) rewrites the same
   summary figures.
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

import h5py

EXE = os.environ["DRUM_KOKKOS"]
ENV = dict(os.environ, OMPI_MCA_ess_singleton_isolated="1")
CASES = {
    "santos": ["--scene", "santos", "--dim", "2", "--omega", "1.45", "--cells", "16", "--time", "5"],
    "balmforth": ["--scene", "balmforth", "--dim", "2", "--omega", "0.4", "--cells", "16", "--time", "8"],
}
COMMON = ["--quiet", "--set", "output.checkpoint_interval=0.05", "--set", "output.snapshot_interval=100",
          "--set", "output.picture_interval=0.5", "--set", "output.pictures=false"]
KEYS = ["regime", "angle_deg", "angle_std_deg", "steady", "theta_start_deg", "theta_stop_deg", "period"]
failures = []


def expect(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def checkpoint_step(out):
    try:
        with h5py.File(os.path.join(out, "checkpoint.h5"), "r") as f:
            return int(f.attrs["step"])
    except (OSError, KeyError):
        return -1


def run(args, out, *extra):
    return subprocess.run([EXE, *args, *COMMON, "--out", out, *extra], capture_output=True, text=True, env=ENV,
                          timeout=900)


def interrupted(args, out, half):
    p = subprocess.Popen([EXE, *args, *COMMON, "--out", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=ENV)
    t0 = time.time()
    while checkpoint_step(out) < half and p.poll() is None and time.time() - t0 < 600:
        time.sleep(0.02)
    p.send_signal(signal.SIGTERM)
    p.communicate(timeout=600)
    return p.returncode


def check(name, args, tmp):
    ref, cut = os.path.join(tmp, name + "_ref"), os.path.join(tmp, name + "_cut")
    r = run(args, ref)
    expect(r.returncode == 0, f"{name}: reference run exits 0 ({r.stderr.strip()[-200:]})")
    a = summary(ref)
    rc = interrupted(args, cut, a["steps"] // 2)
    s_cut = summary(cut)
    expect(rc == 0 and s_cut["status"].startswith("interrupted"), f"{name}: SIGTERM mid-run: {s_cut['status']}")
    expect(0 < s_cut["sim_time"] < a["sim_time"], f"{name}: stopped at t = {s_cut['sim_time']:.3f} s of {a['sim_time']:.3f}")
    r = run(args, cut, "--restart", cut)
    expect(r.returncode == 0, f"{name}: restart exits 0 ({r.stderr.strip()[-200:]})")
    b = summary(cut)
    for k in KEYS:
        expect(a.get(k) == b.get(k), f"{name}: {k} restarted {b.get(k)} == uninterrupted {a.get(k)}")
    r = run(args, cut, "--restart", cut)
    c = summary(cut)
    expect(r.returncode == 0 and c["steps"] == b["steps"], f"{name}: a restart of the finished run takes no step")
    for k in KEYS:
        expect(a.get(k) == c.get(k), f"{name}: {k} after re-summarising {c.get(k)} == {a.get(k)}")
    return a


def main():
    with tempfile.TemporaryDirectory(prefix="drum_restart_tracker_") as tmp:
        a = check("santos", CASES["santos"], tmp)
        # santos must have its window figures (angle, std; 2026-12-24, blend
        # default: rolling, 27.43 +- 1.23 deg, theta_start 28.9; air on the
        # same binary: 27.47 +- 0.53 deg); balmforth carries the oscillation.
        expect(a["angle_deg"] is not None and a["angle_std_deg"] is not None,
               f"santos reference has window figures (angle {a['angle_deg']}, std {a['angle_std_deg']})")
        b = check("balmforth", CASES["balmforth"], tmp)
        expect(b["theta_start_deg"] is not None and b["period"] is not None,
               f"balmforth reference oscillates (theta_start {b['theta_start_deg']}, period {b['period']})")
    print(f"{len(failures)} failure(s)")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
