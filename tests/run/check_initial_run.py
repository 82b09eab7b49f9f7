#!/usr/bin/python3
"""The initial-state run through the real drum_kokkos (issue 2 item 8).

Runs the default 2D scene on 1 and 2 ranks and a bi-disperse 3D scene, and
checks: status 0, the line on stderr saying time stepping is not available,
summary.json with regime "initial", zero steps and the discrete fill equal
to the scene's fill to 1e-10, timeseries.csv, a valid XDMF whose datasets
exist with matching shapes (tools/check_xdmf.py), the HDF5 alpha field
against the summary's granular volume, the section PNGs (size, the bed's
yellow below the fill line, air above), the checkpoint restart, and that a
restart with another scene is refused with status 2 and writes nothing.
"""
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
failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(args, ranks=1):
    cmd = ([*MPIRUN, "-np", str(ranks)] if ranks > 1 else []) + [EXE, *args]
    env = dict(os.environ, OMPI_MCA_ess_singleton_isolated="1")
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)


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


def check_run(out, fill, dim, ranks, bidisperse):
    s = json.load(open(os.path.join(out, "summary.json")))
    expect(s["regime"] == "initial", f"{out}: regime {s['regime']}")
    expect(s["steps"] == 0 and s["sim_time"] == 0, f"{out}: steps/sim_time not zero")
    expect(s["ranks"] == ranks and s["dim"] == dim, f"{out}: ranks/dim {s['ranks']}/{s['dim']}")
    expect(abs(s["fill_discrete"] - fill) <= 1e-10, f"{out}: discrete fill {s['fill_discrete']} vs {fill}")
    expect(s["alpha_min"] >= 0 and s["alpha_max"] <= 1, f"{out}: alpha bounds")
    expect(os.path.exists(os.path.join(out, "timeseries.csv")), f"{out}: timeseries.csv")
    expect(os.path.exists(os.path.join(out, "checkpoint.h5")), f"{out}: checkpoint.h5")
    r = subprocess.run([sys.executable, CHECK_XDMF, os.path.join(out, "fields.xdmf"), "1"], capture_output=True,
                       text=True)
    expect(r.returncode == 0, f"{out}: XDMF check: {r.stdout.strip()}")
    with h5py.File(os.path.join(out, "fields", "snap_00000.h5"), "r") as f:
        alpha, kappa = f["alpha"][...], f["kappa"][...]
        expect(("c" in f) == bidisperse, f"{out}: c dataset presence")
    h = s["h"]
    vol = float(np.sum(alpha * kappa)) * h ** dim
    expect(abs(vol - s["granular_volume"]) <= 1e-12 * vol, f"{out}: HDF5 alpha volume {vol} vs summary")
    pngs = sorted(p for p in os.listdir(out) if p.startswith("section_alpha"))
    expect(len(pngs) == (2 if dim == 3 else 1), f"{out}: section pictures {pngs}")
    w, hgt, bottom = png_size_and_pixel(os.path.join(out, pngs[0]), 340, 650)
    _, _, top = png_size_and_pixel(os.path.join(out, pngs[0]), 340, 150)
    expect(w > 500 and hgt > 500, f"{out}: picture size {w}x{hgt}")
    expect(bottom[0] > 200 and bottom[1] > 200 and bottom[2] < 100, f"{out}: bed pixel not yellow: {bottom}")
    expect(top[2] > top[1] and top[0] < 100, f"{out}: air pixel not dark blue: {top}")
    return s


with tempfile.TemporaryDirectory() as tmp:
    one = os.path.join(tmp, "one")
    r = run(["--omega", "1.45", "--fill", "0.314", "--cells", "48", "--out", one])
    expect(r.returncode == 0, f"default run status {r.returncode}: {r.stderr}")
    expect("time stepping is not yet available" in r.stderr, "no 'not yet available' line on stderr")
    s1 = check_run(one, 0.314, 2, 1, False)

    two = os.path.join(tmp, "two")
    r = run(["--omega", "1.45", "--fill", "0.314", "--cells", "48", "--out", two], ranks=2)
    expect(r.returncode == 0, f"2-rank run status {r.returncode}: {r.stderr}")
    s2 = check_run(two, 0.314, 2, 2, False)
    expect(abs(s1["granular_volume"] - s2["granular_volume"]) <= 1e-14 * s1["granular_volume"],
           "1 and 2 ranks differ in granular volume")

    three = os.path.join(tmp, "three")
    r = run(["--scene", "mix-density-3d", "--cells", "24", "--out", three])
    expect(r.returncode == 0, f"3D run status {r.returncode}: {r.stderr}")
    check_run(three, 0.6, 3, 1, True)
    expect(len([p for p in os.listdir(three) if p.startswith("section_species")]) == 2, "3D species pictures")

    again = os.path.join(tmp, "again")
    r = run(["--omega", "1.45", "--fill", "0.314", "--cells", "48", "--out", again, "--restart", one])
    expect(r.returncode == 0, f"restart status {r.returncode}: {r.stderr}")
    with h5py.File(os.path.join(one, "checkpoint.h5"), "r") as a, h5py.File(os.path.join(again, "checkpoint.h5"), "r") as b:
        expect(np.array_equal(a["alpha"][...], b["alpha"][...]), "restart did not reproduce alpha bitwise")

    other = os.path.join(tmp, "other")
    r = run(["--omega", "1.45", "--fill", "0.3", "--cells", "48", "--out", other, "--restart", one])
    expect(r.returncode == 2, f"restart from another scene: status {r.returncode}")
    expect(len(r.stderr.strip().splitlines()) == 1, f"restart refusal is not one line: {r.stderr!r}")
    expect(not os.path.exists(other), "a refused restart wrote its output folder")

print(f"{0 if failures else 1} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
