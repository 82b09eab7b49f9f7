#!/usr/bin/python3
"""A real `drum_kokkos run` end to end (issue 5 items 3 and 5, docs/run.md).

Runs the default 2D santos section (48 cells, 0.3 s) on 1 and 2 ranks and
checks every output against the others: status 0 and the plain progress
lines on a non-terminal stderr; summary.json (status completed, steps,
sim_time reaching time.end by less than one dt, the solver aggregates equal
to what steps.csv lists step by step, dt min/mean/max, cell_steps_per_s =
open_cells steps / wall_time, mass drift, alpha bounds); steps.csv (one row
per step, t = the running sum of dt); timeseries.csv (its clock: a row at
t = 0, every snapshot_interval / 10, at the end; granular mass conserved to
1e-10, kinetic energy finite); the snapshots at 0, 0.1, 0.2, 0.3 s in a
valid XDMF (fields alpha, p, eta, kappa, u; the HDF5 alpha against the
summary's granular volume); the section pictures at 0, 0.15, 0.3 s (the
bed yellow below the fill line at t = 0); 1 and 2 ranks agree. Then the
restart: from the finished run to a later --time into a new folder (it
steps on from the checkpoint: steps.csv starts at the next step, the state
moves on), at its end time (no step: the same checkpoint bit for bit), and
from another scene (status 2, one line, nothing written). 3D: a short
bi-disperse half-drum run completes with its outputs.
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import zlib
import struct

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
CHECK_XDMF = os.path.join(HERE, "..", "..", "tools", "check_xdmf.py")
EXE = os.environ["DRUM_KOKKOS"]
MPIRUN = os.environ.get("DRUM_MPIRUN", "mpirun --oversubscribe --allow-run-as-root").split()
# DRUM_RUN_EXTRA: more options for every run of the default case (by hand,
# e.g. "--set solver.emptied_pressure=reset" to measure an option's 1 vs 2
# rank agreement; docs/stepper.md). They go first, so ARGS keeps its tail.
EXTRA = os.environ.get("DRUM_RUN_EXTRA", "").split()
ARGS = [*EXTRA, "--omega", "1.45", "--fill", "0.314", "--cells", "48", "--time", "0.3",
        "--set", "output.snapshot_interval=0.1", "--set", "output.picture_interval=0.15"]
from run_checks import expect, failures, ours  # noqa: E402 (tests/run/run_checks.py)


def run(args, ranks=1):
    cmd = ([*MPIRUN, "-np", str(ranks)] if ranks > 1 else []) + [EXE, *args]
    env = dict(os.environ, OMPI_MCA_ess_singleton_isolated="1")
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]])


def png_size_and_pixel(path, x, y):
    """Width, height and the RGB of pixel (x, y) of an 8-bit RGB PNG (no extra deps)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype == 2, "expected 8-bit RGB"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), 3 * w, [], bytearray(3 * w)
    for r in range(h):
        f, line = raw[r * (stride + 1)], bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 3] if i >= 3 else 0
            b = prev[i]
            c = prev[i - 3] if i >= 3 else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, tuple(rows[y][3 * x:3 * x + 3])



def check_run(out, ranks, end=0.3):
    s = json.load(open(os.path.join(out, "summary.json")))
    expect(s["status"] == "completed", f"{out}: status {s['status']}")
    expect(s["regime"] in ("slumping", "rolling", "cascading", "cataracting", "centrifuging"),
           f"{out}: regime {s['regime']}")
    for key in ("angle_deg", "angle_std_deg", "s_shape", "flowing_layer_depth", "surface_velocity_max",
                "regime_evidence"):
        expect(key in s, f"{out}: summary.json lacks {key}")
    expect(os.path.exists(os.path.join(out, "angle.png")), f"{out}: no angle.png")
    expect(os.path.getsize(os.path.join(out, "profiles.csv")) > 0, f"{out}: empty profiles.csv")
    expect(s["ranks"] == ranks and s["dim"] == 2, f"{out}: ranks/dim {s['ranks']}/{s['dim']}")
    hs, steps = table(os.path.join(out, "steps.csv"))
    col = {n: i for i, n in enumerate(hs)}
    n = s["steps"]
    expect(n > 10 and steps.shape[0] == n, f"{out}: {n} steps, {steps.shape[0]} rows in steps.csv")
    expect(np.array_equal(steps[:, col["step"]], np.arange(1, n + 1)), f"{out}: steps.csv step column")
    ps = s.get("per_step", {})
    expect(sorted(ps) == sorted(hs), f"{out}: summary per_step columns {sorted(ps)} vs steps.csv {sorted(hs)}")
    for name in ps:
        expect(np.array_equal(np.array(ps[name], dtype=float), steps[:, col[name]]),
               f"{out}: summary per_step {name} differs from steps.csv")
    dt = steps[:, col["dt"]]
    expect(np.allclose(np.cumsum(dt), steps[:, col["t"]], rtol=1e-12, atol=0), f"{out}: t is not the sum of dt")
    expect(s["sim_time"] == steps[-1, col["t"]], f"{out}: sim_time {s['sim_time']} vs last step")
    expect(end <= s["sim_time"] < end + dt[-1] + 1e-12, f"{out}: sim_time {s['sim_time']} vs end {end}")
    for solver in ("poisson", "viscous"):
        it, res = steps[:, col[solver + "_iterations"]], steps[:, col[solver + "_residual"]]
        a = s[solver]
        expect(abs(a["iterations_mean"] - it.mean()) <= 1e-12 * it.mean(), f"{out}: {solver} iterations_mean")
        expect(a["iterations_max"] == it.max() and a["residual_max"] == res.max(), f"{out}: {solver} max")
        expect(0 < a["residual_max"] <= 1e-5, f"{out}: {solver} residual_max {a['residual_max']}")
    expect(s["dt"]["min"] == dt.min() and s["dt"]["max"] == dt.max(), f"{out}: dt min/max")
    expect(abs(s["dt"]["mean"] - dt.mean()) <= 1e-12 * dt.mean(), f"{out}: dt mean")
    expect(s["dt"]["max"] <= 0.01, f"{out}: dt above dt_max")
    cps = s["open_cells"] * n / s["wall_time"]
    expect(abs(s["cell_steps_per_s"] - cps) <= 1e-9 * cps, f"{out}: cell_steps_per_s")
    expect(abs(s["mass_drift"]) <= 1e-10, f"{out}: mass drift {s['mass_drift']}")
    expect(s["alpha_min"] >= -1e-12 and s["alpha_max"] <= 1 + 1e-12, f"{out}: alpha bounds")

    ht, ts = table(os.path.join(out, "timeseries.csv"))
    c = {n: i for i, n in enumerate(ht)}
    for name in ("t", "dt", "kinetic_energy", "granular_mass", "mass_drift", "alpha_min", "alpha_max"):
        expect(name in c, f"{out}: timeseries column {name}")
    t = ts[:, c["t"]]
    expect(t[0] == 0 and t[-1] == s["sim_time"] and np.all(np.diff(t) > 0), f"{out}: timeseries t")
    # Clock: a row at the first step end past every multiple of 0.01 s, so
    # every row but the last opens a new 0.01 s bin.
    bins = np.floor(t / 0.01 + 1e-9)
    expect(np.all(np.diff(bins[:-1]) >= 1) and abs(len(t) - (end / 0.01 + 1)) <= 2,
           f"{out}: {len(t)} timeseries rows for a 0.01 s clock")
    expect(np.all(np.abs(ts[:, c["mass_drift"]]) <= 1e-10), f"{out}: timeseries mass drift")
    m = ts[:, c["granular_mass"]]
    expect(np.all(np.abs(m - m[0]) <= 1e-10 * m[0]), f"{out}: granular mass not conserved")
    ke = ts[:, c["kinetic_energy"]]
    expect(ke[0] == 0 and np.all(np.isfinite(ke)) and ke[-1] > 0, f"{out}: kinetic energy {ke[0]} .. {ke[-1]}")

    r = subprocess.run([sys.executable, CHECK_XDMF, os.path.join(out, "fields.xdmf"), "4"], capture_output=True,
                       text=True)
    expect(r.returncode == 0, f"{out}: XDMF check: {r.stdout.strip()}")
    with h5py.File(os.path.join(out, "fields", "snap_00003.h5"), "r") as f:
        for name in ("alpha", "p", "eta", "kappa", "u"):
            expect(name in f, f"{out}: snapshot lacks {name}")
        alpha, kappa = f["alpha"][...], f["kappa"][...]
        eta = f["eta"][...]
        expect(np.all(eta[kappa > 0] >= 0) and np.all(np.isfinite(eta)), f"{out}: eta negative or not finite")
    vol = float(np.sum(alpha * kappa)) * s["h"] ** 2
    expect(abs(vol - s["granular_volume"]) <= 1e-12 * vol, f"{out}: HDF5 alpha volume {vol} vs summary")
    pngs = sorted(p for p in os.listdir(out) if p.startswith("section_alpha"))
    expect(pngs == [f"section_alpha_{i:05d}.png" for i in range(3)], f"{out}: section pictures {pngs}")
    w, hgt, bottom = png_size_and_pixel(os.path.join(out, pngs[0]), 340, 650)
    _, _, top = png_size_and_pixel(os.path.join(out, pngs[0]), 340, 150)
    expect(w > 500 and hgt > 500, f"{out}: picture size {w}x{hgt}")
    expect(bottom[0] > 200 and bottom[1] > 200 and bottom[2] < 100, f"{out}: bed pixel not yellow: {bottom}")
    expect(top[2] > top[1] and top[0] < 100, f"{out}: air pixel not dark blue: {top}")
    return s


def checkpoint(out):
    with h5py.File(os.path.join(out, "checkpoint.h5"), "r") as f:
        return {k: f[k][...] for k in ("alpha", "u_x", "u_y", "p")}, int(f.attrs["step"]), float(f.attrs["time"])


with tempfile.TemporaryDirectory() as tmp:
    one = os.path.join(tmp, "one")
    r = run([*ARGS, "--out", one])
    expect(r.returncode == 0, f"default run status {r.returncode}: {r.stderr}")
    lines = ours(r.stderr)
    expect(any("steps/s" in l and "ETA" in l and "rev" in l for l in lines), f"no progress line: {r.stderr!r}")
    expect(not any("\r" in l for l in lines), "progress redrawn with \\r on a non-terminal stderr")
    expect("done" in lines[-1], f"last line: {lines[-1]!r}")
    s1 = check_run(one, 1)

    two = os.path.join(tmp, "two")
    r = run([*ARGS, "--out", two, "--quiet"], ranks=2)
    expect(r.returncode == 0, f"2-rank run status {r.returncode}: {r.stderr}")
    expect(ours(r.stderr) == [], f"--quiet printed: {r.stderr!r}")
    s2 = check_run(two, 2)
    a, b = checkpoint(one), checkpoint(two)
    expect(a[1] == b[1], f"1 and 2 ranks took {a[1]} and {b[1]} steps")
    if a[1] == b[1]:
        for k in a[0]:
            d = float(np.max(np.abs(a[0][k] - b[0][k]))) / max(1e-300, float(np.max(np.abs(a[0][k]))))
            print(f"1 vs 2 ranks: {k} max relative difference {d:.3g}")
            expect(d <= 1e-13, f"1 and 2 ranks differ in {k} by {d:.3g} (relative to its max)")

    # Restart to a later end: it continues the run (it does not start over).
    later = os.path.join(tmp, "later")
    r = run([*ARGS[:-6], "--time", "0.4", *ARGS[-4:], "--out", later, "--restart", one, "--quiet"])
    expect(r.returncode == 0, f"restart to --time 0.4 status {r.returncode}: {r.stderr}")
    hs, steps = table(os.path.join(later, "steps.csv"))
    expect(steps[0, 0] == s1["steps"] + 1, f"restart's first step {steps[0, 0]}, expected {s1['steps'] + 1}")
    sl = json.load(open(os.path.join(later, "summary.json")))
    expect(sl["steps"] == s1["steps"] + steps.shape[0] and sl["sim_time"] >= 0.4, "restart summary steps/time")
    expect(sl["per_step"]["step"][0] == s1["steps"] + 1 and len(sl["per_step"]["dt"]) == steps.shape[0],
           "restart summary per_step: the segment's steps (as its steps.csv)")
    c0, c1 = checkpoint(one), checkpoint(later)
    expect(not np.array_equal(c0[0]["u_x"], c1[0]["u_x"]), "the restarted run's state did not move on")
    expect(abs(sl["mass_drift"]) <= 1e-10, f"restart mass drift {sl['mass_drift']} (relative to t = 0)")

    # Restart at its own end: nothing to step, the same state.
    again = os.path.join(tmp, "again")
    r = run([*ARGS, "--out", again, "--restart", one, "--quiet"])
    expect(r.returncode == 0, f"restart at the end status {r.returncode}: {r.stderr}")
    c2 = checkpoint(again)
    expect(c2[1] == c0[1] and all(np.array_equal(c0[0][k], c2[0][k]) for k in c0[0]),
           "a restart at the end time changed the state")

    other = os.path.join(tmp, "other")
    r = run(["--omega", "1.45", "--fill", "0.3", "--cells", "48", "--out", other, "--restart", one])
    expect(r.returncode == 2, f"restart from another scene: status {r.returncode}")
    expect(len(ours(r.stderr)) == 1, f"restart refusal is not one line: {r.stderr!r}")
    expect(not os.path.exists(other), "a refused restart wrote its output folder")

    three = os.path.join(tmp, "three")
    r = run(["--scene", "mix-density-3d", "--cells", "24", "--time", "0.01", "--out", three, "--quiet"])
    expect(r.returncode == 0, f"3D run status {r.returncode}: {r.stderr}")
    s3 = json.load(open(os.path.join(three, "summary.json")))
    expect(s3["dim"] == 3 and s3["status"] == "completed", f"3D summary {s3['dim']} {s3['status']}")
    expect(abs(s3["mass_drift"]) < 1e-10, f"3D mass drift {s3['mass_drift']}")
    expect(s3["regime"] in ("slumping", "rolling", "cascading", "cataracting", "centrifuging"),
           f"3D regime {s3['regime']}")
    expect(len([p for p in os.listdir(three) if p.startswith("section_species")]) >= 2, "3D species pictures")
    expect(os.path.exists(os.path.join(three, "profiles.csv")), "3D profiles.csv")

print(f"{0 if failures else 1} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
