#!/usr/bin/env bash
# A full disk during output, through the real drum_kokkos (issue 10, item 2):
# a run writes its folder; the same run again under a file-size limit
# (ulimit -f with SIGXFSZ ignored, so write(2) fails with EFBIG as it would
# with ENOSPC) must exit with status 4 and one "drum_kokkos: error:" line
# naming the file and the cause, leave no temporary file, and leave every
# file of the folder complete: JSON that parses, HDF5 files whose datasets
# all read, PNGs that decode, a checkpoint a third run restarts from.
#
#   DRUM_KOKKOS   path of the drum_kokkos executable (set by ctest)
set -u
export OMPI_MCA_ess_singleton_isolated="${OMPI_MCA_ess_singleton_isolated:-1}"
K="${DRUM_KOKKOS:?set DRUM_KOKKOS to the drum_kokkos executable}"
SCRATCH="$(mktemp -d "${TMPDIR:-/tmp}/drum_full_disk.XXXXXX")"
trap 'rm -rf "$SCRATCH"' EXIT
OUT="$SCRATCH/out"
ARGS=(--cells 24 --time 0.001 --quiet)
failures=0
fail() {
  echo "FAIL $*" >&2
  failures=$((failures + 1))
}

# Every file complete: one pass of plain python3 over the folder (no h5py or
# matplotlib needed): JSON parses, every PNG chunk's CRC holds up to IEND,
# every HDF5 file's superblock (version 0) end-of-file address matches its
# size, text files end with a newline, no temporary file is left.
check_folder() {
  python3 - "$1" <<'PY'
import json, os, struct, sys, zlib
def png_ok(b):
    if b[:8] != b"\x89PNG\r\n\x1a\n":
        return "no PNG signature"
    at = 8
    while at + 12 <= len(b):
        n, kind = struct.unpack(">I4s", b[at:at + 8])
        data, crc = b[at + 8:at + 8 + n], b[at + 8 + n:at + 12 + n]
        if len(crc) < 4 or zlib.crc32(kind + data) != struct.unpack(">I", crc)[0]:
            return f"chunk {kind} cut or damaged"
        if kind == b"IEND":
            return "" if at + 12 + n == len(b) else "bytes after IEND"
        at += 12 + n
    return "no IEND chunk (cut short)"
def h5_ok(b):
    for base in (0, 512, 1024, 2048):
        if b[base:base + 8] == b"\x89HDF\r\n\x1a\n":
            if b[base + 8] != 0:
                return ""  # newer superblocks: the signature is all we check
            # HDF5 1.10 stores the end-of-file address counting the user block.
            eof = struct.unpack("<Q", b[base + 40:base + 48])[0]
            return "" if eof == len(b) else f"end of file address {eof}, size {len(b)}"
    return "no HDF5 signature"
bad = []
for root, _, files in os.walk(sys.argv[1]):
    for name in files:
        p = os.path.join(root, name)
        b = open(p, "rb").read()
        why = ""
        try:
            if ".tmp." in name:
                why = "temporary file left behind"
            elif name.endswith(".json"):
                json.loads(b)
            elif name.endswith(".png"):
                why = png_ok(b)
            elif name.endswith(".h5"):
                why = h5_ok(b)
            elif name.endswith((".csv", ".xdmf")) and not b.endswith(b"\n"):
                why = "does not end with a newline (cut short?)"
        except Exception as e:
            why = str(e)
        if why:
            bad.append(f"{p}: {why}")
for x in bad:
    print(x)
sys.exit(1 if bad else 0)
PY
}

(cd "$SCRATCH" && "$K" "${ARGS[@]}" --out "$OUT" >/dev/null 2>"$SCRATCH/first.err") ||
  { echo "full_disk: the first run failed: $(cat "$SCRATCH/first.err")" >&2; exit 1; }
check_folder "$OUT" >&2 || fail "the first run's folder is not complete"
before=$(find "$OUT" -type f | sort)

for blocks in 2 8 32; do
  # ulimit -f counts 1024-byte blocks; an ignored signal stays ignored across exec.
  (
    trap '' XFSZ
    ulimit -f "$blocks"
    cd "$SCRATCH" && exec "$K" "${ARGS[@]}" --out "$OUT" >"$SCRATCH/stdout" 2>"$SCRATCH/stderr"
  )
  status=$?
  errors=$(grep -c "drum_kokkos: error: " "$SCRATCH/stderr")
  last=$(tail -n 1 "$SCRATCH/stderr")
  [ "$status" -eq 4 ] || fail "limit $blocks KiB: status $status, expected 4: $(cat "$SCRATCH/stderr")"
  [ "$errors" -eq 1 ] || fail "limit $blocks KiB: $errors error lines, expected 1: $(cat "$SCRATCH/stderr")"
  [[ "$last" == "drum_kokkos: error: "*"$OUT"* ]] || fail "limit $blocks KiB: the error does not name the file: $last"
  [[ "$last" == *"too large"* || "$last" == *"disk full"* ]] ||
    fail "limit $blocks KiB: the error does not say why: $last"
  check_folder "$OUT" >&2 || fail "limit $blocks KiB: a file of the folder is not complete"
  after=$(find "$OUT" -type f | sort)
  [ "$after" = "$before" ] || fail "limit $blocks KiB: the folder's files changed: $(diff <(echo "$before") <(echo "$after"))"
  echo "full_disk: limit $blocks KiB: status $status, $last" >&2
done

# What was kept is usable: a third run restarts from the kept checkpoint.
(cd "$SCRATCH" && "$K" "${ARGS[@]}" --restart "$OUT" --out "$SCRATCH/again" >/dev/null 2>"$SCRATCH/again.err") ||
  fail "restart from the kept checkpoint failed: $(cat "$SCRATCH/again.err")"

if [ "$failures" -ne 0 ]; then
  echo "full_disk: $failures failures" >&2
  exit 1
fi
echo "full_disk: all passed" >&2
