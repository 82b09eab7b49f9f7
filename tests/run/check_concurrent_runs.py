#!/usr/bin/python3
"""Several drum_kokkos runs on one node at once (core/mpi_environment.hpp).

Singletons started without an MPI daemon (OMPI_MCA_ess_singleton_isolated,
as in containers and in every other script test here) share one Open MPI
session directory; the first run to finish removes it. Before the fix, a
run still going then printed "unable to open file for mmap" on each HDF5
file it opened and could fail to create its checkpoint (status 4). Here a
long run writes a checkpoint and a snapshot every few steps while five
short runs start and finish beside it: every run must exit 0 with its
checkpoint and summary, and nothing from Open MPI on any stderr. The long
run is open-ended (time.end far beyond the test) and is stopped by SIGTERM
once the short ones are done, so that it outlives them on any machine load
(a fixed 4 s once ended first on a loaded CI machine); SIGTERM writes its
checkpoint and summary and exits 0 (docs/run.md) with one line on stderr.
"""
import os
import signal
import subprocess
import sys
import tempfile

EXE = os.environ["DRUM_KOKKOS"]
ENV = dict(os.environ, OMPI_MCA_ess_singleton_isolated="1")
ENV.pop("OMPI_MCA_sharedfp", None)  # the default is what users get
COMMON = ["--scene", "santos", "--dim", "2", "--cells", "16", "--quiet", "--set", "output.picture_interval=100"]
LONG = ["--time", "1000", "--set", "output.checkpoint_interval=0.05", "--set", "output.snapshot_interval=0.1"]
SHORT = ["--time", "0.3", "--set", "output.checkpoint_interval=0.05"]
from run_checks import expect, failures  # noqa: E402 (tests/run/run_checks.py)


def outputs_complete(out):
    return all(os.path.exists(os.path.join(out, f)) for f in ("checkpoint.h5", "summary.json"))


with tempfile.TemporaryDirectory(prefix="drum_concurrent_") as tmp:
    long_out = os.path.join(tmp, "long")
    long_run = subprocess.Popen([EXE, *COMMON, *LONG, "--out", long_out], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, env=ENV)
    for i in range(5):
        out = os.path.join(tmp, f"short{i}")
        r = subprocess.run([EXE, *COMMON, *SHORT, "--out", out], capture_output=True, text=True, env=ENV, timeout=300)
        expect(r.returncode == 0, f"short run {i} exits 0 (status {r.returncode}: {r.stderr.strip()[-300:]})")
        expect(r.stderr.strip() == "", f"short run {i} writes nothing on stderr ({r.stderr.strip()[:300]})")
        expect(outputs_complete(out), f"short run {i} has its checkpoint and summary")
    still_running = long_run.poll() is None
    if still_running:
        long_run.send_signal(signal.SIGTERM)
    _, err = long_run.communicate(timeout=600)
    print(f"the long run was {'still' if still_running else 'no longer'} running when the five short ones ended")
    expect(still_running, "the long run outlives the short ones (else the test proves nothing)")
    expect(long_run.returncode == 0, f"long run exits 0 (status {long_run.returncode}: {err.strip()[-300:]})")
    other = [l for l in err.strip().splitlines() if "interrupted by SIGTERM" not in l]
    expect(other == [], f"long run writes nothing on stderr but its SIGTERM line ({' | '.join(other)[:300]})")
    expect(outputs_complete(long_out), "long run has its checkpoint and summary")

print(f"{len(failures)} failure(s)" if failures else "ok: six concurrent singleton runs, all complete and quiet")
sys.exit(1 if failures else 0)
