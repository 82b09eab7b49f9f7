#!/usr/bin/python3
"""A stand-in for Slurm's sbatch in the sweep test: runs the --wrap command
at once, in this process's environment, once per --array index (with
SLURM_ARRAY_TASK_ID set and --output's %a filled in), and prints a job id
like `sbatch --parsable`. Jobs run in submission order, so a dependency on
an earlier job is always met."""
import os
import subprocess
import sys

args = sys.argv[1:]
opts, wrap = {}, None
for n, a in enumerate(args):
    if a == "--wrap":
        wrap = args[n + 1]
    elif a.startswith("--") and "=" in a:
        k, v = a[2:].split("=", 1)
        opts[k] = v
if wrap is None:
    sys.exit("fake sbatch: no --wrap")
tasks = [None]
if "array" in opts:
    span = opts["array"].split("%")[0]
    lo, hi = span.split("-")
    tasks = range(int(lo), int(hi) + 1)
status = 0
for k in tasks:
    env = dict(os.environ, SLURM_NTASKS=opts.get("ntasks", "1"))
    out = opts.get("output", "slurm-%a.out")
    if k is not None:
        env["SLURM_ARRAY_TASK_ID"] = str(k)
        out = out.replace("%a", str(k))
    with open(out, "w") as f:
        r = subprocess.run(["bash", "-c", wrap], stdout=f, stderr=subprocess.STDOUT, env=env)
    with open(out, "a") as f:
        f.write(f"exit status {r.returncode}\n")
print("4242")
