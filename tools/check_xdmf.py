#!/usr/bin/python3
"""Check an XDMF file written by drum_kokkos (fields.xdmf).

Usage: check_xdmf.py FILE.xdmf [EXPECTED_GRIDS]

Checks that the file is well-formed XML, that it is a temporal collection
whose Times increase, and that every HDF DataItem points at an existing file
and dataset whose shape equals the DataItem's Dimensions (and, for
attributes, matches the cell count of the grid's Topology). Exit status 0
when everything holds, 1 with one line per problem otherwise.
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py


def dims(text):
    return tuple(int(v) for v in text.split())


def check(path, expected_grids=None):
    problems = []
    root = ET.parse(path).getroot()  # raises on malformed XML
    base = os.path.dirname(os.path.abspath(path))
    coll = root.find("Domain/Grid")
    if coll is None or coll.get("CollectionType") != "Temporal":
        return ["no temporal collection under Domain"]
    grids = coll.findall("Grid")
    if expected_grids is not None and len(grids) != expected_grids:
        problems.append(f"{len(grids)} grids, expected {expected_grids}")
    times = []
    for g in grids:
        name = g.get("Name")
        t = g.find("Time")
        times.append(float(t.get("Value")) if t is not None else float("nan"))
        topo = g.find("Topology")
        nodes = dims(topo.get("Dimensions"))
        cells = tuple(n - 1 for n in nodes)
        for att in g.findall("Attribute"):
            item = att.find("DataItem")
            want = dims(item.get("Dimensions"))
            if want[:3] != cells:
                problems.append(f"{name}/{att.get('Name')}: Dimensions {want} do not match cells {cells}")
            fname, _, dset = item.text.strip().partition(":")
            fpath = os.path.join(base, fname)
            if not os.path.exists(fpath):
                problems.append(f"{name}: missing file {fname}")
                continue
            with h5py.File(fpath, "r") as f:
                if dset not in f:
                    problems.append(f"{name}: {fname} has no dataset {dset}")
                elif f[dset].shape != want:
                    problems.append(f"{name}: {fname}:{dset} has shape {f[dset].shape}, Dimensions say {want}")
    if any(b <= a for a, b in zip(times, times[1:])):
        problems.append(f"times do not increase: {times}")
    return problems


if __name__ == "__main__":
    expected = int(sys.argv[2]) if len(sys.argv) > 2 else None
    try:
        found = check(sys.argv[1], expected)
    except (ET.ParseError, OSError, ValueError, AttributeError) as e:
        found = [f"cannot check {sys.argv[1]}: {e}"]
    for p in found:
        print(p)
    sys.exit(1 if found else 0)
