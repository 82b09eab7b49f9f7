#!/usr/bin/python3
"""The cycle bound of issue 5 item 2: every step's viscous solve converges
(solver.viscous_tol, 1e-8 relative to the masked rhs) in 15 V-cycles or
fewer, through the start-up of the ding and santos drums at the resolutions
the CI test (`viscous steps: santos start-up ...`, 2D N = 32, 64) does not
reach. Runs drum_kokkos on each case and reads viscous_iterations of its
steps.csv; prints per case the steps, mean, max (step, t) and the steps above
the bound with their times, and exits 1 when any step of any case exceeds it
(2 when a run itself fails). Long (hours on 2 shared cores at the full set):
a validation entry, not in CI.

    DRUM_KOKKOS=build/drivers/drum_kokkos tests/viscous/cycle_bound.py [--out DIR] [--case NAME ...]
        [--bound 15] [--set KEY=VALUE ...] [--check DIR ...]

Cases (name: scene, dim, cells, end time): santos2d128 / santos2d256 (0.6 s,
the bed's yield under its plug at 0.2 .. 0.6 s), ding2d64 / ding2d128 / ding2d256 (2.6 s,
its start-up), santos3d16 / santos3d24 / santos3d32 (0.7 s), santos3d48 / santos3d64
(0.1 s: the peak of steps 2-3 and the steps after it; a 64 run is ~40 min on one
loaded core), ding3d48 (0.2 s) / ding3d64 (0.1 s). --check DIR re-reads the
steps.csv of finished runs instead of running (any folder of drum_kokkos).
"""
import argparse
import csv
import os
import subprocess
import sys

CASES = {
    "santos2d128": ("santos", 2, 128, 0.6),
    "santos2d256": ("santos", 2, 256, 0.6),
    "ding2d64": ("ding", 2, 64, 2.6),
    "ding2d128": ("ding", 2, 128, 2.6),
    "ding2d256": ("ding", 2, 256, 2.6),
    "santos3d16": ("santos", 3, 16, 0.7),
    "santos3d24": ("santos", 3, 24, 0.7),
    "santos3d32": ("santos", 3, 32, 0.7),
    # The 3D start-up peaks (docs/viscous.md "Session 10"): santos at steps 2-3
    # (the first dt = 0.01 s steps from rest) and on single steps after them,
    # ding at step 2; the windows are the ones measured there.
    "santos3d48": ("santos", 3, 48, 0.1),
    "santos3d64": ("santos", 3, 64, 0.1),
    "ding3d48": ("ding", 3, 48, 0.2),
    "ding3d64": ("ding", 3, 64, 0.1),
}


def read_steps(folder):
    with open(os.path.join(folder, "steps.csv")) as f:
        return [(int(r["step"]), float(r["t"]), int(r["viscous_iterations"])) for r in csv.DictReader(f)]


def report(name, rows, bound):
    if not rows:
        print(f"{name}: no steps")
        return False
    over = [(s, t, n) for s, t, n in rows if n > bound]
    top = max(rows, key=lambda r: r[2])
    mean = sum(r[2] for r in rows) / len(rows)
    where = " ".join(f"{n}@{t:.3f}" for s, t, n in over[:12]) + (" ..." if len(over) > 12 else "")
    print(f"{name}: {len(rows)} steps to t = {rows[-1][1]:.3f} s, mean {mean:.2f}, max {top[2]} "
          f"(step {top[0]}, t = {top[1]:.3f}), {len(over)} above {bound}{': ' + where if over else ''}")
    return not over


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="/tmp/cycle_bound")
    ap.add_argument("--case", nargs="*", default=list(CASES), choices=list(CASES))
    ap.add_argument("--bound", type=int, default=15)
    ap.add_argument("--set", action="append", default=[], help="scene override for every run")
    ap.add_argument("--check", nargs="*", help="folders of finished runs to check instead")
    a = ap.parse_args()
    if a.check:
        ok = all([report(d, read_steps(d), a.bound) for d in a.check])
        return 0 if ok else 1
    exe = os.environ.get("DRUM_KOKKOS", "build/drivers/drum_kokkos")
    ok = True
    for name in a.case:
        scene, dim, cells, t_end = CASES[name]
        out = os.path.join(a.out, name)
        cmd = [exe, "--scene", scene, "--dim", str(dim), "--cells", str(cells), "--time", str(t_end), "--out", out,
               "--quiet", "--set", "output.snapshot_interval=100", "--set", "output.picture_interval=100",
               "--set", "output.checkpoint_interval=100"]
        for s in a.set:
            cmd += ["--set", s]
        if subprocess.run(cmd).returncode != 0:
            print(f"{name}: run failed: {' '.join(cmd)}")
            return 2
        ok = report(name, read_steps(out), a.bound) and ok
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
