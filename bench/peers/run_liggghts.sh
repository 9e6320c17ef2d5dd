#!/usr/bin/env bash
# One LIGGGHTS run of the standard engine benchmark (bench/README.md) on one core, for
# interleaved comparisons with grainwave-bench (bench/README.md, "Comparing builds").
# Usage: bench/peers/run_liggghts.sh N        N = 4500 or 50000
# Needs the Debian package liggghts (LIGGGHTS-PUBLIC 3.8.0: apt-get install liggghts) and python3.
# Env: PACKINGS (default bench/data, shipped with the repository), OUT (work folder, default
# build/peers), PIN=<cpu> to pin the run with taskset.
# Prints: liggghts N=<N> particle_steps_per_s=<x> loop_s=<t> contacts_per_particle=<z> atoms_end=<n>
set -euo pipefail
N=${1:?usage: run_liggghts.sh N}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
PACK=${PACKINGS:-$ROOT/bench/data}/pack_${N}.txt
[ -f "$PACK" ] || { echo "run_liggghts.sh: no packing $PACK (set PACKINGS)" >&2; exit 1; }
command -v liggghts >/dev/null || { echo "run_liggghts.sh: liggghts not found (apt-get install liggghts)" >&2; exit 1; }
OUT=${OUT:-$ROOT/build/peers}
mkdir -p "$OUT"
DATA=$OUT/pack_${N}.data
LN=$(python3 "$HERE/liggghts_data.py" "$PACK" "$DATA")  # prints "L N"
L=${LN% *}
RUN=$(mktemp -d "$OUT/run${N}.XXXX")
cd "$RUN"
export OMP_NUM_THREADS=1
CMD=(liggghts -echo none -screen none -log log.liggghts -in "$HERE/liggghts_hm.in" -var data "$DATA" -var L "$L")
[ -n "${PIN:-}" ] && CMD=(taskset -c "$PIN" "${CMD[@]}")
"${CMD[@]}" >/dev/null 2>err.txt || { cat err.txt log.liggghts >&2; exit 1; }
# The timed run is the last "Loop time" line (the warm-up run comes first).
LOOP=$(grep '^Loop time of' log.liggghts | tail -1 | awk '{print $4}')
STEPS=$(grep '^Loop time of' log.liggghts | tail -1 | awk '{print $9}')
END=$(grep '^BENCH_END' log.liggghts | tail -1)
Z=$(sed -n 's/.*contacts_per_particle=\([^ ]*\).*/\1/p' <<<"$END")
NA=$(sed -n 's/.*atoms=\([^ ]*\).*/\1/p' <<<"$END")
result=$(awk -v n="$N" -v s="$STEPS" -v t="$LOOP" -v z="$Z" -v na="$NA" 'BEGIN {
  printf "liggghts N=%d particle_steps_per_s=%.4g loop_s=%s contacts_per_particle=%.4f atoms_end=%s\n",
         n, n * s / t, t, z, na }')
echo "$result"
[ "${KEEP:-0}" = 1 ] || rm -rf "$RUN"
