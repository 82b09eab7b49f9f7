#!/usr/bin/env bash
# Bad input through the real drum_kokkos (INTERFACE.md): every case must exit
# with status 2, print exactly ONE line on stderr that names the offending
# value or option, print nothing on stdout, and write nothing: each case runs
# in a fresh empty folder (its --out, and the default out/, point inside it)
# that must still be empty afterwards, and the fixture folder must be
# unchanged. A few good inputs (scenes, --help) must exit 0.
#
#   DRUM_KOKKOS   path of the drum_kokkos executable (set by ctest)
#   DRUM_MPIRUN   optional mpirun command line, for one 2-rank case
set -u
# A singleton MPI start without the orted daemon: halves the ~80 starts'
# time and changes nothing the cases check.
export OMPI_MCA_ess_singleton_isolated="${OMPI_MCA_ess_singleton_isolated:-1}"
K="${DRUM_KOKKOS:?set DRUM_KOKKOS to the drum_kokkos executable}"
SCRATCH="$(mktemp -d "${TMPDIR:-/tmp}/drum_bad_input.XXXXXX")"
trap 'rm -rf "$SCRATCH"' EXIT
FX="$SCRATCH/fixtures"
mkdir -p "$FX"

# ---- fixtures: scene files and paths the cases point at
GOOD_SCENE='[drum]
radius = 0.1
omega = 1.0
fill = 0.3
[material]
rho_p = 2500
d_p = 1e-3
mu_s = 0.4
mu_2 = 0.6
[grid]
cells = 32
[time]
end = 1.0
'
printf '%s' "$GOOD_SCENE" >"$FX/good.toml"
printf '%s[drum\n' "$GOOD_SCENE" >"$FX/syntax.toml"
printf '%s' "$GOOD_SCENE" | sed 's/^radius = 0.1/radiuss = 0.1/' >"$FX/unknown_key.toml"
printf '%s' "$GOOD_SCENE" | sed 's/^cells = 32/cells = "many"/' >"$FX/wrong_type.toml"
printf '%s' "$GOOD_SCENE" | sed 's/^fill = 0.3/fill = nan/' >"$FX/nan_fill.toml"
printf '%s[wind]\nspeed = 3.0\n' "$GOOD_SCENE" >"$FX/unknown_section.toml"
printf '%s[species2]\nrho_p = 1230\nd_p = 1e-3\nmu_s = 0.5\nmu_2 = 0.45\n' "$GOOD_SCENE" >"$FX/bad_species.toml"
printf '%s[species2]\nrho_p = 1230\n' "$GOOD_SCENE" >"$FX/half_species.toml"
printf '%s' "$GOOD_SCENE" | sed 's/^end = 1.0/end = 1.0\nrevs = 2.0/' >"$FX/end_and_revs.toml"
printf '%s' "$GOOD_SCENE" | sed 's/^mu_2 = 0.6/mu_2 = inf/' >"$FX/inf_mu2.toml"
printf '%s' "$GOOD_SCENE" | sed 's/^radius = 0.1/radius = -inf/' >"$FX/minus_inf_radius.toml"
printf '%s' "$GOOD_SCENE" | sed 's/^cells = 32/cells = nan/' >"$FX/nan_cells.toml"
printf '%s' "$GOOD_SCENE" | sed 's/^d_p = 1e-3/d_p = 1e999/' >"$FX/huge_dp.toml"
printf '%s[species2]\nrho_p = 1230\nd_p = nan\nmu_s = 0.4\nmu_2 = 0.6\n' "$GOOD_SCENE" >"$FX/nan_species.toml"
printf '%s' "$GOOD_SCENE" | sed 's/^radius = 0.1/radius = "0.1"/' >"$FX/string_radius.toml"
printf '%s' "$GOOD_SCENE" | sed 's/^fill = 0.3/fill = 1.0/' >"$FX/full_drum.toml"
printf '%s[output]\npictures = 1\n' "$GOOD_SCENE" >"$FX/int_pictures.toml"
printf 'drum = 3\n%s' "$GOOD_SCENE" | sed 's/^\[drum\]$/[drum2]/' >"$FX/drum_not_table.toml"
: >"$FX/empty.toml"
printf '\000\377\376garbage\000\n' >"$FX/garbage.toml"
mkdir -p "$FX/folder.toml"
echo "not a folder" >"$FX/file"

# Restart fixtures: one real run's checkpoint, then damaged copies of it.
RUN_ARGS=(--cells 16 --time 0.001 --quiet)
if ! (cd "$SCRATCH" && "$K" "${RUN_ARGS[@]}" --out "$FX/run" >/dev/null 2>"$SCRATCH/fixture.err") ||
  [ ! -s "$FX/run/checkpoint.h5" ]; then
  echo "bad_input: cannot make the restart fixture: $(cat "$SCRATCH/fixture.err")" >&2
  exit 1
fi
CKPT="$FX/run/checkpoint.h5"
CKPT_SIZE=$(stat -c %s "$CKPT")
mkdir -p "$FX/truncated" "$FX/corrupt" "$FX/empty" "$FX/text" "$FX/folder/checkpoint.h5"
head -c $((CKPT_SIZE / 2)) "$CKPT" >"$FX/truncated/checkpoint.h5"
# Corrupt: 8 bytes in the middle of the file flipped (plain python3: no h5py needed).
cp "$CKPT" "$FX/corrupt/checkpoint.h5"
python3 - "$FX/corrupt/checkpoint.h5" <<'PY' || exit 1
import os, sys
off = os.path.getsize(sys.argv[1]) // 2
with open(sys.argv[1], "r+b") as out:
    out.seek(off)
    b = out.read(8)
    out.seek(off)
    out.write(bytes(x ^ 0x5A for x in b))
PY
: >"$FX/empty/checkpoint.h5"
echo "not a checkpoint" >"$FX/text/checkpoint.h5"
# Names, sizes and file mtimes; not folder mtimes: Open MPI's MPI-IO (OMPIO)
# creates and removes a shared-file-pointer file next to a file it opens,
# even read-only, which touches the restart folder's mtime and nothing else.
fixture_state() { (cd "$FX" && find . \( -type d -printf '%p\n' \) -o \( -printf '%p %s %T@\n' \) | sort | md5sum); }
FX_STATE="$(fixture_state)"

n=0
failures=0
declare -A seen

fail() {
  echo "FAIL [$n] $*" >&2
  failures=$((failures + 1))
}

# check_case N EXPECT ARG...: runs one case in its folder; failures go to
# $SCRATCH/fail.N (cases run a few at a time: most of a case's time is the
# MPI start-up, not CPU).
check_case() {
  local id="$1" expect="$2"
  shift 2
  local dir="$SCRATCH/case$id" key="$*" out="$SCRATCH/stdout.$id" err="$SCRATCH/stderr.$id"
  # Own TMPDIR: concurrent singleton MPI starts race on Open MPI's session folder.
  mkdir -p "$SCRATCH/tmp.$id"
  (cd "$dir" && TMPDIR="$SCRATCH/tmp.$id" "$K" "$@" >"$out" 2>"$err")
  local status=$? lines msg
  lines=$(wc -l <"$err")
  msg="$(cat "$err")"
  {
    [ "$status" -eq 2 ] || echo "FAIL [$id] $key: status $status, expected 2 (stderr: $msg)"
    [ "$lines" -eq 1 ] || echo "FAIL [$id] $key: $lines lines on stderr, expected 1: $msg"
    [ -s "$out" ] && echo "FAIL [$id] $key: wrote to stdout: $(head -c 200 "$out")"
    case "$msg" in
      "drum_kokkos: error: "*) ;;
      *) echo "FAIL [$id] $key: message does not start with 'drum_kokkos: error: ': $msg" ;;
    esac
    [[ "$msg" == *"$expect"* ]] || echo "FAIL [$id] $key: message does not name '$expect': $msg"
    [ -z "$(ls -A "$dir")" ] || echo "FAIL [$id] $key: wrote into its folder: $(ls -A "$dir")"
  } >"$SCRATCH/fail.$id"
  [ -n "${VERBOSE:-}" ] && echo "[$id] $msg" >&2
  return 0
}

# bad EXPECT ARG...: ARGs may use @OUT@ (an output folder inside the case's
# fresh folder) and @FX@ (the fixture folder).
bad() {
  local expect="$1"
  shift
  n=$((n + 1))
  mkdir -p "$SCRATCH/case$n"
  local args=() a
  for a in "$@"; do
    a="${a//@OUT@/$SCRATCH/case$n/out}"
    a="${a//@FX@/$FX}"
    args+=("$a")
  done
  local key="$*"
  [ -n "${seen[$key]:-}" ] && fail "duplicate case: $key"
  seen[$key]=1
  while [ "$(jobs -rp | wc -l)" -ge 4 ]; do wait -n; done
  check_case "$n" "$expect" "${args[@]}" &
}

# ---- the command line itself
bad "--frobnicate" --frobnicate --out @OUT@
bad "frob" frob
bad "--omega" --omega
bad "--omega" --omega 1 --omega 2 --out @OUT@
bad "drum.fill" --set drum.fill --out @OUT@
bad "--set =3" --set =3 --out @OUT@
bad "--fill" --fill 0.3 scenes
bad "--restart" --restart @FX@/nothing_here --out @OUT@
bad "--restart" --restart @FX@ --out @OUT@

# ---- scenes and keys
bad "nope" --scene nope --out @OUT@
bad "drum.radus" --set drum.radus=0.1 --out @OUT@
bad "[wind]" --set wind.speed=3 --out @OUT@
bad "missing.toml" --scene @FX@/missing.toml --out @OUT@
bad "syntax.toml" --scene @FX@/syntax.toml --out @OUT@
bad "radiuss" --scene @FX@/unknown_key.toml --out @OUT@
bad "[wind]" --scene @FX@/unknown_section.toml --out @OUT@
bad "grid.cells" --scene @FX@/wrong_type.toml --out @OUT@
bad "drum.fill" --scene @FX@/nan_fill.toml --out @OUT@
bad "species2.mu_2" --scene @FX@/bad_species.toml --out @OUT@
bad "species2.d_p" --scene @FX@/half_species.toml --out @OUT@
bad "time.revs" --scene @FX@/end_and_revs.toml --out @OUT@
bad "folder.toml" --scene @FX@/folder.toml --out @OUT@

# ---- types, NaN and infinities
bad "fast" --omega fast --out @OUT@
bad "grid.cells" --cells 1.5 --out @OUT@
bad "grid.dim" --dim two --out @OUT@
bad "drum.fill" --fill nan --out @OUT@
bad "drum.omega" --omega inf --out @OUT@
bad "drum.omega" --omega -inf --out @OUT@
bad "output.pictures" --set output.pictures=maybe --out @OUT@
bad "init.motion" --set init.motion=spinning --out @OUT@

bad "material.eta_max" --set material.eta_max=nan --out @OUT@
bad "drum.radius" --set drum.radius=inf --out @OUT@
bad "material.mu_s" --set material.mu_s=-nan --out @OUT@
bad "time.dt_max" --set time.dt_max=1e400 --out @OUT@
bad "output.checkpoint_interval" --set output.checkpoint_interval=-inf --out @OUT@
bad "drum.omega" --omega nan --out @OUT@
bad "time.end" --time nan --out @OUT@
bad "time.revs" --revs inf --out @OUT@
bad "grid.cells" --cells nan --out @OUT@
bad "grid.cells" --cells 1e3 --out @OUT@
bad "solver.picard" --set solver.picard=inf --out @OUT@
bad "grid.dim" --set grid.dim=nan --out @OUT@
bad "output.pictures" --set output.pictures=nan --out @OUT@
bad "init.motion" --set init.motion=nan --out @OUT@
bad "material.mu_2" --scene @FX@/inf_mu2.toml --out @OUT@
bad "drum.radius" --scene @FX@/minus_inf_radius.toml --out @OUT@
bad "grid.cells" --scene @FX@/nan_cells.toml --out @OUT@
bad "huge_dp.toml" --scene @FX@/huge_dp.toml --out @OUT@
bad "species2.d_p" --scene @FX@/nan_species.toml --out @OUT@
bad "drum.radius" --scene @FX@/string_radius.toml --out @OUT@
bad "output.pictures" --scene @FX@/int_pictures.toml --out @OUT@
bad "[drum] table" --scene @FX@/drum_not_table.toml --out @OUT@
bad "drum.radius" --scene @FX@/empty.toml --out @OUT@
bad "garbage.toml" --scene @FX@/garbage.toml --out @OUT@

# ---- ranges and consistency
bad "drum.radius" --set drum.radius=-0.1 --out @OUT@
bad "drum.radius" --set drum.radius=0 --out @OUT@
bad "drum.radius" --set drum.radius=12 --out @OUT@
bad "drum.fill" --fill 0 --out @OUT@
bad "drum.fill" --fill 1 --out @OUT@
bad "drum.fill" --fill -0.1 --out @OUT@
bad "material.mu_2" --set material.mu_2=0.3 --out @OUT@
bad "material.mu_2" --set material.mu_2=0.39 --out @OUT@
bad "material.mu_s" --set material.mu_s=0 --out @OUT@
bad "material.d_p" --set material.d_p=0 --out @OUT@
bad "material.d_p" --set material.d_p=-1e-3 --out @OUT@
bad "material.d_p" --set material.d_p=0.5 --out @OUT@
bad "material.rho_p" --set material.rho_p=1.0 --out @OUT@
bad "material.phi" --set material.phi=0 --out @OUT@
bad "material.eta_max" --set material.eta_max=-5 --out @OUT@
bad "material.i0" --set material.i0=-0.2 --out @OUT@
bad "air.eta" --set air.eta=0 --out @OUT@
bad "grid.dim" --dim 4 --out @OUT@
bad "grid.cells" --cells 2 --out @OUT@
bad "grid.cells" --cells 100000 --out @OUT@
bad "drum.length" --scene mix-colour --dim 3 --out @OUT@
bad "time.co" --set time.co=0 --out @OUT@
bad "time.co" --set time.co=1.5 --out @OUT@
bad "time.co_alpha" --set time.co_alpha=1.5 --out @OUT@
bad "time.dt_max" --set time.dt_max=0 --out @OUT@
bad "time.end" --time 5 --revs 3 --out @OUT@
bad "time.revs" --revs -2 --out @OUT@
bad "time.end" --time 0 --out @OUT@
bad "time.revs" --omega 0 --out @OUT@
bad "solver.poisson_tol" --set solver.poisson_tol=-1e-8 --out @OUT@
bad "solver.viscous_tol" --set solver.viscous_tol=-1 --out @OUT@
bad "solver.picard" --set solver.picard=-3 --out @OUT@
bad "solver.viscous_wall_band" --set solver.viscous_wall_band=4 --out @OUT@
bad "solver.viscous_wall_layers" --set solver.viscous_wall_layers=-1 --out @OUT@
bad "solver.viscous_scaled_guess" --set solver.viscous_scaled_guess=2 --out @OUT@
bad "output.snapshot_interval" --set output.snapshot_interval=0 --out @OUT@
bad "drum.fill" --fill 1.2
bad "drum.fill" --scene @FX@/full_drum.toml --out @OUT@
bad "drum.fill" --fill 1e-400 --out @OUT@
bad "material.mu_2" --scene santos --set material.mu_s=0.55 --out @OUT@
bad "species2.mu_2" --scene mix-density --set species2.mu_2=0.40 --out @OUT@
bad "species2.mu_2" --scene mix-density --set species2.mu_s=0.7 --out @OUT@
bad "grid.cells" --cells 7 --out @OUT@
bad "grid.cells" --cells -32 --out @OUT@
bad "grid.cells" --scene pohlman-short --cells 8 --out @OUT@
bad "grid.cells" --scene mix-density-3d --set drum.length=100 --cells 4096 --out @OUT@
bad "drum.length" --scene pohlman-long --set drum.length=-0.2 --out @OUT@

# ---- restart files: another scene, damaged files (nothing may be written)
bad "another scene" --restart @FX@/run "${RUN_ARGS[@]}" --fill 0.35 --out @OUT@
bad "grid" --restart @FX@/run --cells 24 --time 0.001 --out @OUT@
bad "truncated or corrupt" --restart @FX@/truncated "${RUN_ARGS[@]}" --out @OUT@
bad "corrupt" --restart @FX@/corrupt "${RUN_ARGS[@]}" --out @OUT@
bad "truncated or corrupt" --restart @FX@/empty "${RUN_ARGS[@]}" --out @OUT@
bad "not an HDF5 file" --restart @FX@/text "${RUN_ARGS[@]}" --out @OUT@
bad "checkpoint.h5" --restart @FX@/folder "${RUN_ARGS[@]}" --out @OUT@
bad "--restart" --restart @FX@/file "${RUN_ARGS[@]}" --out @OUT@
bad "material.mu_2" --scene santos --set material.mu_2=0.2

# ---- output folder
bad "$FX/file" --out @FX@/file/sub
bad "$FX/file" --out @FX@/file
bad "/proc/drum_out" --out /proc/drum_out/run
bad "/sys/drum_out" --out /sys/drum_out
bad "/dev/null" --out /dev/null/run
bad "/dev/full" --out /dev/full
bad "--out: must name a folder" --out ""
bad "--out: must name a folder" converge poisson-mms --out ""

# ---- sweep
bad "1,,2" sweep --omega 1,,2 --fill 0.3 --out @OUT@
bad "0:16:8:log" sweep --omega 0:16:8:log --fill 0.3 --out @OUT@
bad "1:16" sweep --omega 1:16 --fill 0.3 --out @OUT@
bad "drum.fill" sweep --omega 1.45 --fill 0.3:1.2:4 --out @OUT@
bad "--jobs" sweep --omega 1.45 --fill 0.3 --jobs 0 --out @OUT@
bad "--out" sweep --omega 1.45 --fill 0.3
bad "--fill" sweep --omega 1.45 --out @OUT@
bad "$FX/file" sweep --omega 1.45 --fill 0.3 --out @FX@/file/sub

# ---- converge
bad "nosuch" converge nosuch --out @OUT@
bad "--cells" converge rest --cells 16,x --out @OUT@
bad "--cells" converge rest --cells 16,2 --out @OUT@
bad "--out" converge rest
bad "--omega" converge rest --omega 1 --out @OUT@

wait
for ((id = 1; id <= n; id++)); do
  if [ -s "$SCRATCH/fail.$id" ]; then
    cat "$SCRATCH/fail.$id" >&2
    failures=$((failures + 1))
  fi
done
[ "$(fixture_state)" = "$FX_STATE" ] || fail "a case changed the fixture folder"
echo "bad_input: $n bad inputs checked" >&2
[ "$n" -ge 40 ] || fail "only $n bad inputs, at least 40 are required"

# ---- good inputs
good() {
  local dir="$SCRATCH/good"
  mkdir -p "$dir"
  (cd "$dir" && "$K" "$@" >"$SCRATCH/stdout" 2>"$SCRATCH/stderr")
  local status=$?
  [ "$status" -eq 0 ] || fail "$*: status $status, expected 0: $(cat "$SCRATCH/stderr")"
  [ -s "$SCRATCH/stderr" ] && fail "$*: wrote to stderr: $(cat "$SCRATCH/stderr")"
  [ -z "$(ls -A "$dir")" ] || fail "$*: wrote into its folder"
  rm -rf "$dir"
}
good scenes
for s in santos santos-low balmforth ding pohlman-long pohlman-short mix-colour mix-density mix-density-3d default; do
  grep -q "^$s " "$SCRATCH/stdout" || fail "scenes does not list $s"
done
[ "$(wc -l <"$SCRATCH/stdout")" -ge 10 ] || fail "scenes lists fewer than 10 scenes"
good --help
grep -q "Usage" "$SCRATCH/stdout" || fail "--help prints no usage"
good sweep --help
grep -q -- "--jobs" "$SCRATCH/stdout" || fail "sweep --help does not show --jobs"
good converge --help
grep -q "CASE" "$SCRATCH/stdout" || fail "converge --help does not show CASE"

# ---- the same one line from 2 ranks (rank 0 reports)
if [ -n "${DRUM_MPIRUN:-}" ]; then
  dir="$SCRATCH/mpi"
  mkdir -p "$dir"
  (cd "$dir" && $DRUM_MPIRUN -np 2 "$K" --fill 1.5 --out "$dir/out" >"$SCRATCH/stdout" 2>"$SCRATCH/stderr")
  status=$?
  [ "$status" -eq 2 ] || fail "mpirun -np 2 --fill 1.5: status $status, expected 2"
  count=$(grep -c "drum_kokkos: error: drum.fill = 1.5" "$SCRATCH/stderr")
  [ "$count" -eq 1 ] || fail "mpirun -np 2 --fill 1.5: the error line appears $count times"
  [ -z "$(ls -A "$dir")" ] || fail "mpirun -np 2 --fill 1.5: wrote into its folder"
fi

if [ "$failures" -ne 0 ]; then
  echo "bad_input: $failures failures" >&2
  exit 1
fi
echo "bad_input: all passed" >&2
