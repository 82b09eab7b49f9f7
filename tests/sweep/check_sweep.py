#!/usr/bin/python3
"""drum_kokkos sweep through the real executable (issue 7 item 8).

1. A 2 x 2 sweep at --cells 32 and a short --time on 2 ranks (2 groups of 1
   rank): status 0, four case folders with summary.json and the sweep's
   record, sweep.csv with 4 rows all finished (omega, fill, froude and
   figures from summary.json), regime_map.png a valid PNG of the size the
   sweep draws, sweep.json. Rerun: nothing is redone (records untouched).
   Other arguments on the same folder: status 2, one line, nothing changed.
2. A 3 x 2 sweep on 2 ranks killed with SIGKILL after its first finished
   case: sweep.csv (if any) is a whole table; resumed, the cases finished
   before are not redone (record and summary mtimes unchanged), the final
   sweep.csv has all 6 rows finished.
3. --jobs 2 without MPI: 3 cases as child processes, run.log per case; a
   SIGKILLed --jobs sweep leaves no child running.
4. Failing cases (a Poisson tolerance no solve reaches: every run stops
   with status 3): each recorded failed with its message, the sweep goes on
   through all of them and exits 3; rerun skips them; --retry-failed reruns.
5. --case K / --merge (the Slurm job-array path), and drivers/sweep_slurm.sh
   with stand-ins for sbatch and srun (tests/sweep/fake_*): all cases done
   and merged; after one case's record is removed (a task that timed out),
   resubmitting reruns that case only.
"""
import csv
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SLURM_SCRIPT = os.path.join(HERE, "..", "..", "drivers", "sweep_slurm.sh")
EXE = os.environ["DRUM_KOKKOS"]
MPIRUN = os.environ.get("DRUM_MPIRUN", "mpirun --oversubscribe --allow-run-as-root").split()
ENV = dict(os.environ, OMPI_MCA_ess_singleton_isolated="1")
RUN = ["--cells", "32", "--time", "0.05"]
failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def command(args, ranks):
    return ([*MPIRUN, "-np", str(ranks)] if ranks > 1 else []) + [EXE, "sweep", *args]


def run(args, ranks=1):
    return subprocess.run(command(args, ranks), capture_output=True, text=True, env=ENV, timeout=600)


def png_size(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    n, kind = struct.unpack(">I4s", data[8:16])
    if kind != b"IHDR":
        return None
    w, h = struct.unpack(">II", data[16:24])
    # The image data must decompress to h rows of 1 + 3 w bytes.
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if kind == b"IDAT":
            idat += data[pos + 8:pos + 8 + n]
        pos += 12 + n
    return (w, h) if len(zlib.decompress(idat)) == h * (1 + 3 * w) else None


def table(out):
    with open(os.path.join(out, "sweep.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def mtimes(out, folder):
    d = os.path.join(out, folder)
    return (os.stat(os.path.join(d, "sweep_case.json")).st_mtime_ns, os.stat(os.path.join(d, "summary.json")).st_mtime_ns)


def done_folders(out):
    return sorted(d for d in os.listdir(out) if os.path.isfile(os.path.join(out, d, "sweep_case.json")))


def check_basic(tmp):
    out = os.path.join(tmp, "basic")
    args = ["--omega", "1.45,4.08", "--fill", "0.2,0.314", *RUN, "--out", out]
    r = run(args, ranks=2)
    expect(r.returncode == 0, f"2x2 on 2 ranks: status {r.returncode}: {r.stderr[-800:]}")
    folders = ["omega1.45_fill0.2", "omega1.45_fill0.314", "omega4.08_fill0.2", "omega4.08_fill0.314"]
    expect(done_folders(out) == folders, f"2x2: case folders {done_folders(out)}")
    rows = table(out)
    expect(len(rows) == 4, f"2x2: {len(rows)} rows in sweep.csv")
    for row, folder in zip(rows, folders):
        expect(row["folder"] == folder and row["status"] == "finished", f"2x2: row {row['folder']} {row['status']}")
        fr = float(row["omega"]) ** 2 * 0.0975 / 9.81
        expect(abs(float(row["froude"]) - fr) < 1e-12 * fr + 1e-15, f"2x2: froude {row['froude']} vs {fr}")
        expect(row["ranks"] == "1", f"2x2: case {folder} ran on {row['ranks']} ranks, not a group of 1")
        expect(float(row["steps"]) > 0 and float(row["wall_time"]) > 0, f"2x2: {folder} steps/wall_time missing")
    expect(sum("sweep: case " in l for l in r.stderr.splitlines()) == 4, "2x2: not one progress line per case")
    expect("ETA" in r.stderr and "(2 slots)" in r.stderr, "2x2: progress lines without ETA over 2 slots")
    expect(png_size(os.path.join(out, "regime_map.png")) == (1120, 600), "2x2: regime_map.png invalid")
    expect(os.path.isfile(os.path.join(out, "sweep.json")), "2x2: no sweep.json")

    before = {f: mtimes(out, f) for f in folders}
    r = run(args, ranks=2)
    expect(r.returncode == 0 and "4 done before, 0 to run" in r.stderr, f"rerun: {r.returncode} {r.stderr[-300:]}")
    expect(all(mtimes(out, f) == before[f] for f in folders), "rerun: a finished case was redone")

    snapshot = {f: os.stat(os.path.join(out, f)).st_mtime_ns for f in ["sweep.csv", "sweep.json"]}
    r = run(["--omega", "1.45,4.08", "--fill", "0.2,0.3", *RUN, "--out", out])
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    expect(r.returncode == 2 and len(lines) == 1 and "fill" in lines[0], f"other arguments: {r.returncode} {lines}")
    expect(all(os.stat(os.path.join(out, f)).st_mtime_ns == t for f, t in snapshot.items()),
           "other arguments: the sweep folder was written")
    expect(not os.path.exists(os.path.join(out, "omega1.45_fill0.3")), "other arguments: a case folder was made")


def check_kill_resume(tmp):
    out = os.path.join(tmp, "killed")
    args = ["--omega", "1.45,4.08,8.91", "--fill", "0.2,0.314", *RUN, "--out", out]
    p = subprocess.Popen(command(args, 2), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=ENV,
                         start_new_session=True)
    t0 = time.time()
    while time.time() - t0 < 300 and p.poll() is None:
        if os.path.isdir(out) and done_folders(out):
            break
        time.sleep(0.01)
    os.killpg(p.pid, signal.SIGKILL)  # mpirun and its ranks, as a batch system's kill would
    p.wait()
    time.sleep(0.5)
    done = done_folders(out)
    expect(1 <= len(done) < 6, f"kill: {len(done)} cases finished when killed (want some, not all)")
    if os.path.isfile(os.path.join(out, "sweep.csv")):
        rows = table(out)
        expect(len(rows) == 6 and all(r["case"] != "" for r in rows), "kill: sweep.csv is not a whole table")
    before = {f: mtimes(out, f) for f in done}
    r = run(args, ranks=2)
    expect(r.returncode == 0, f"resume: status {r.returncode}: {r.stderr[-800:]}")
    expect(f"{len(done)} done before, {6 - len(done)} to run" in r.stderr, f"resume: {r.stderr[:300]}")
    expect(all(mtimes(out, f) == before[f] for f in done), "resume: a case finished before the kill was redone")
    rows = table(out)
    expect(len(rows) == 6 and all(r["status"] == "finished" for r in rows), "resume: sweep.csv incomplete")
    expect(len(done_folders(out)) == 6, "resume: not every case folder has its record")


def check_jobs(tmp):
    out = os.path.join(tmp, "jobs")
    r = run(["--omega", "1.45,4.08,8.91", "--fill", "0.314", *RUN, "--jobs", "2", "--out", out])
    expect(r.returncode == 0, f"--jobs 2: status {r.returncode}: {r.stderr[-800:]}")
    rows = table(out)
    expect(len(rows) == 3 and all(r["status"] == "finished" for r in rows), "--jobs 2: rows not all finished")
    expect(all(os.path.isfile(os.path.join(out, r["folder"], "run.log")) for r in rows), "--jobs 2: no run.log")
    expect("as 2 processes at a time" in r.stderr and "(2 slots)" in r.stderr, "--jobs 2: not 2 processes")

    # SIGKILL of the sweep alone: its children must not live on as orphans
    # writing into folders that the resumed sweep clears.
    out = os.path.join(tmp, "jobs_killed")
    p = subprocess.Popen(command(["--omega", "1.45,4.08", "--fill", "0.314", "--cells", "32", "--time", "5",
                                  "--jobs", "2", "--out", out], 1), stderr=subprocess.DEVNULL, env=ENV)
    t0 = time.time()
    while time.time() - t0 < 60 and len(processes_writing(out)) < 2:
        time.sleep(0.05)
    expect(len(processes_writing(out)) == 2, "--jobs 2: two children not seen")
    p.kill()
    p.wait()
    t0 = time.time()
    while time.time() - t0 < 20 and processes_writing(out):
        time.sleep(0.1)
    expect(not processes_writing(out), "--jobs 2: children outlived a SIGKILLed sweep")


def processes_writing(out):
    """Pids of `drum_kokkos run` processes whose command line names a folder under out."""
    pids = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            args = open(f"/proc/{pid}/cmdline", "rb").read().split(b"\0")
        except OSError:
            continue
        if b"run" in args and any(a.startswith(out.encode() + b"/") for a in args):
            pids.append(pid)
    return pids


def check_failures(tmp):
    for jobs in ["1", "2"]:
        out = os.path.join(tmp, "fail" + jobs)
        args = ["--omega", "1.45,4.08", "--fill", "0.314", *RUN, "--set", "solver.poisson_tol=1e-30",
                "--jobs", jobs, "--out", out]
        r = run(args)
        expect(r.returncode == 3, f"failing cases (--jobs {jobs}): status {r.returncode}, want 3")
        rows = table(out)
        expect(len(rows) == 2 and all(x["status"] == "failed" and x["message"] for x in rows),
               f"failing cases (--jobs {jobs}): rows {[(x['status'], x['message']) for x in rows]}")
        expect("2 failed" in r.stderr, f"failing cases (--jobs {jobs}): no summary line")
        before = {x["folder"]: mtimes(out, x["folder"]) for x in rows}
        r = run(args)
        expect(r.returncode == 3 and "2 done before, 0 to run" in r.stderr, f"failed rerun: {r.stderr[-300:]}")
        r = run(args + ["--retry-failed"])
        expect("0 done before, 2 to run" in r.stderr, f"--retry-failed: {r.stderr[-300:]}")
        expect(all(mtimes(out, f) != t for f, t in before.items()), "--retry-failed: a failed case was not rerun")


def check_array(tmp):
    out = os.path.join(tmp, "array")
    args = ["--omega", "1.45,4.08", "--fill", "0.314", *RUN, "--out", out]
    r = run(args + ["--case", "1"])
    expect(r.returncode == 0 and done_folders(out) == ["omega4.08_fill0.314"], f"--case 1: {r.stderr[-300:]}")
    expect(not os.path.exists(os.path.join(out, "sweep.csv")), "--case writes sweep.csv (the merge does)")
    r = run(args + ["--merge"])
    expect(r.returncode == 3, f"--merge with a case not run: status {r.returncode}, want 3")
    rows = table(out)
    expect([x["status"] for x in rows] == ["pending", "finished"], f"--merge: {[x['status'] for x in rows]}")
    r = run(args + ["--case", "0"])
    r = run(args + ["--merge"])
    expect(r.returncode == 0 and [x["status"] for x in table(out)] == ["finished"] * 2, "--merge after both cases")
    expect(png_size(os.path.join(out, "regime_map.png")) is not None, "--merge: regime_map.png invalid")


def check_slurm_script(tmp):
    out = os.path.join(tmp, "slurm")
    bin_dir = os.path.join(tmp, "bin")
    os.makedirs(bin_dir, exist_ok=True)
    shutil.copy(os.path.join(HERE, "fake_srun.sh"), os.path.join(bin_dir, "srun"))
    env = dict(ENV, PATH=bin_dir + os.pathsep + os.environ["PATH"], SBATCH=os.path.join(HERE, "fake_sbatch.py"),
               RANKS_PER_CASE="2", DRUM_MPIRUN=" ".join(MPIRUN))
    cmd = [SLURM_SCRIPT, out, "--omega", "1.45,4.08", "--fill", "0.314", *RUN]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    expect(r.returncode == 0 and "2 cases in array job 4242" in r.stdout, f"slurm script: {r.stdout} {r.stderr}")
    rows = table(out)
    expect(len(rows) == 2 and all(x["status"] == "finished" and x["ranks"] == "2" for x in rows),
           f"slurm script: rows {[(x['status'], x['ranks']) for x in rows]}")
    expect("exit status 0" in open(os.path.join(out, "slurm", "merge.log")).read(), "slurm script: merge failed")
    redo = rows[1]["folder"]
    os.remove(os.path.join(out, redo, "sweep_case.json"))
    before = {x["folder"]: mtimes(out, x["folder"]) for x in rows if x["folder"] != redo}
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    expect(r.returncode == 0 and all(mtimes(out, f) == t for f, t in before.items()),
           "slurm resubmit: a finished case was redone")
    expect(all(x["status"] == "finished" for x in table(out)), "slurm resubmit: the removed case was not rerun")
    r = subprocess.run([SLURM_SCRIPT, out, "--omega", "1.45", "--fill", "1.5", *RUN], capture_output=True,
                       text=True, env=env, timeout=60)
    expect(r.returncode != 0 and "drum.fill" in r.stderr, "slurm script: bad input submitted anyway")


def main():
    with tempfile.TemporaryDirectory(prefix="drum_sweep_") as tmp:
        checks = [check_basic, check_kill_resume, check_jobs, check_failures, check_array, check_slurm_script]
        only = os.environ.get("DRUM_SWEEP_CHECKS")  # e.g. check_jobs,check_array while debugging
        for check in checks:
            if only and check.__name__ not in only.split(","):
                continue
            t = time.time()
            check(tmp)
            print(f"{check.__name__}: {time.time() - t:.1f} s")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all sweep checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
