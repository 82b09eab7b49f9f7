#!/usr/bin/env bash
# Section "drums3d": the 3D half drums of CASES.md (santos at its four
# speeds, pohlman-long, pohlman-short) on a mesh ladder, full mode only: the
# end-wall effect (angle on the end wall against the symmetry plane, the
# axial surface-velocity profile). Quick and smoke calls keep a drums3d.md
# written by an earlier full call, else write a line saying how to make it.
#   drums3d.sh smoke|quick|full OUTDIR
# VAL_SCENES (space-separated scene names, or scene@omega for one speed of a
# scene, e.g. "pohlman-long santos@1.45") and VAL_MAX_CELLS restrict a full
# call to some scenes and meshes (a partial full run on a small machine; the
# report lists the runs it has).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
MODE="$1" OUT="$2"
if [ "$MODE" != full ]; then
  if [ ! -f "$OUT/drums3d.md" ] || ! grep -q 'Mode `full`' "$OUT/drums3d.md"; then
    printf '## 3D half drums\n\nNot run in mode `%s`: `tests/validation/run.sh --full --sections drums3d`.\n' "$MODE" > "$OUT/drums3d.md"
  fi
  exit 0
fi
# Meshes from the 2D study (REPORT.md, drums section): at 32 cells the 2D
# angle is within ~1 degree and the surface speed within ~15% of 48 cells.
# santos at all four speeds of the 2D section: Mellmann's regime sequence in
# the half drum (issue 6), from 24 cells (the coarsest 2D mesh whose verdicts
# hold at 48 cells).
CASES="pohlman-short 4.08 --revs=3 24 32 48
pohlman-long 4.08 --revs=3 24 32 48
santos 1.45 --revs=3 24 32 48
santos 4.08 --revs=3 24 32
santos 8.91 --revs=3 24 32
santos 16.4 --revs=3 24 32"
list="$OUT/drums3d_runs.txt" todo="$OUT/drums3d_todo.txt"
: > "$list"
: > "$todo"
while read -r scene omega dur cells; do
  if [ -n "${VAL_SCENES:-}" ] && [[ " $VAL_SCENES " != *" $scene "* ]] &&
     [[ " $VAL_SCENES " != *" $scene@$omega "* ]]; then continue; fi
  rev_over_8=$(/usr/bin/python3 -c "import math; print(2 * math.pi / $omega / 8)")
  for n in $cells; do
    dir="$OUT/runs/3d/$scene-w$omega-n$n"
    line="$dir --scene $scene --dim 3 --omega $omega --cells $n ${dur/=/ } --set output.picture_interval=$rev_over_8 --set output.snapshot_interval=1000 --set output.checkpoint_interval=1000"
    # Over the cap a mesh is not run, but reported if an earlier call ran it.
    if [ "$n" -le "${VAL_MAX_CELLS:-100000}" ]; then
      echo "$line" >> "$todo"
    elif [ ! -f "$dir/summary.json" ]; then
      continue
    fi
    echo "$line" >> "$list"
  done
done <<< "$CASES"
xargs -r -P "${VAL_JOBS:-1}" -L 1 "$HERE/run_one.sh" < "$todo"
/usr/bin/python3 "$HERE/drums_report.py" --mode "$MODE" --out "$OUT" --runs "$list" --name drums3d \
  --title "3D half drums"
