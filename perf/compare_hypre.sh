#!/bin/bash
# drum_perf poisson against hypre PFMG-PCG (issue 3's bar), one sitting,
# interleaved: for every case hypre first, then ours at once, on 1 and 2
# ranks. POISSON.md §8 timing on both sides: setup (hypre: PCGSetup, ours:
# hierarchy + coefficients; matrix assembly excluded) + best-of-NREP solve
# from zero to 1e-8.
#
#   perf/compare_hypre.sh [BUILD_DIR] [OUT_DIR]
#   env: HYPRE=<hypre_drum> (built by ../shared/peers/hypre/run.sh's Makefile,
#        default /tmp/poisson_anchor_build/hypre_drum), NPS="1 2", NREP=2,
#        CASES="2:1024:0 3:128:0 2:1024:30 3:128:30" (dim:N:tilt),
#        OURS_EXTRA="--huge 0 ..." (more drum_perf poisson arguments),
#        ODS="1 0" (our transfers, drum_perf poisson --od: 1 operator-dependent,
#        the benchmark's default; 0 linear, the time step's default)
#
# Prints one markdown row per case, rank count and --od: iterations, setup,
# solve, total for both, ours/hypre, and the load average before hypre's run
# (every --od of a case runs right after the same hypre run).
set -eo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
BUILD="${1:-$HERE/../build}"
OUT="${2:-/tmp/drum_vs_hypre}"
HYPRE="${HYPRE:-/tmp/poisson_anchor_build/hypre_drum}"
NPS="${NPS:-1 2}"; NREP="${NREP:-2}"; ODS="${ODS:-1 0}"
CASES="${CASES:-2:1024:0 3:128:0 2:1024:30 3:128:30}"
export OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$OUT"; : > "$OUT/raw.txt"
echo "| case | np | load | hypre it | hypre setup | hypre solve | hypre total | od | ours it | ours setup (coef) | ours solve | ours total | ours/hypre |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for np in $NPS; do
  for c in $CASES; do
    IFS=: read -r dim n tilt <<< "$c"
    load=$(cut -d' ' -f1 /proc/loadavg)
    h=$(nice -n 5 mpirun --allow-run-as-root -np "$np" "$HYPRE" -dim "$dim" -N "$n" -cut 1 -tilt "$tilt" -nrep "$NREP" -solver pfmg 2>/dev/null | grep '^RESULT')
    echo "$h" >> "$OUT/raw.txt"
    for od in $ODS; do
      o=$(nice -n 5 mpirun --allow-run-as-root -np "$np" "$BUILD/perf/drum_perf" poisson --dim "$dim" --n "$n" --cut 1 --tilt "$tilt" --nrep "$NREP" --od "$od" --json $OURS_EXTRA 2>/dev/null | grep '^{')
      echo "$o" >> "$OUT/raw.txt"
      /usr/bin/python3 - "$h" "$o" "$dim" "$n" "$tilt" "$np" "$load" "$od" <<'PY'
import json, sys
h, o, dim, n, tilt, np_, load, od = sys.argv[1:]
kv = dict(t.split("=", 1) for t in h.split()[1:] if "=" in t)
d = json.loads(o)
hs, hv, hit = float(kv["setup_s"]), float(kv["solve1e-8_s"]), kv["it1e-8"]
os_, ov = d["setup_s"], d["solve_s"]
case = f"{dim}D N={n}" + (f" tilt {tilt}" if tilt != "0" else "")
print(f"| {case} | {np_} | {load} | {hit} | {hs:.3f} | {hv:.3f} | {hs + hv:.3f} | {od} | {d['iterations']} | "
      f"{os_:.3f} ({d['coefficients_s']:.3f}) | {ov:.3f} | {os_ + ov:.3f} | {(os_ + ov) / (hs + hv):.2f} |")
PY
    done
  done
done
