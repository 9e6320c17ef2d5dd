#!/usr/bin/env bash
# Interleaved runs of grainwave-bench builds (and the LIGGGHTS peer) on the standard case: round
# after round, each program once (A B C A B C …), then each one's median particle-steps/s and its
# ratio to the first. On this project's shared machines only such ratios compare (bench/README.md).
# Usage: bench/compare.sh [--rounds R] [--size 4500|50000] [--law hertz-mindlin|li-fjaer-bonded]
#                         [--threads T] [--peer] BENCH...
#   BENCH: grainwave-bench executables; --peer adds bench/peers/run_liggghts.sh (Hertz–Mindlin).
# Env: PACKINGS (default bench/data, the packings shipped with the repository).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
PACKINGS=${PACKINGS:-$HERE/data}
rounds=5 size=4500 law=hertz-mindlin threads=1 peer=0
benches=()
while [ $# -gt 0 ]; do
  case $1 in
    --rounds) rounds=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --law) law=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --peer) peer=1; shift ;;
    -*) echo "compare.sh: unknown option $1 (allowed: --rounds --size --law --threads --peer)" >&2
        exit 2 ;;
    *) benches+=("$1"); shift ;;
  esac
done
case $law in
  hertz-mindlin) law_args=(--law hertz-mindlin) ;;
  li-fjaer-bonded) law_args=(--law li-fjaer --bonded) ;;
  *) echo "compare.sh: --law $law: allowed hertz-mindlin, li-fjaer-bonded" >&2; exit 2 ;;
esac
[ ${#benches[@]} -gt 0 ] || [ $peer = 1 ] || { echo "compare.sh: no program to run" >&2; exit 2; }
pack=$PACKINGS/pack_$size.txt
[ -f "$pack" ] || { echo "compare.sh: no packing $pack (set PACKINGS)" >&2; exit 1; }
results=$(mktemp)
trap 'rm -f "$results"' EXIT
for ((r = 1; r <= rounds; ++r)); do
  for b in "${benches[@]}"; do
    json=$("$b" engine "${law_args[@]}" --packing "$pack" --steps 2000 --threads "$threads" --json)
    x=$(python3 -c 'import json, sys; print(json.load(sys.stdin)["particle_steps_per_s"])' <<<"$json")
    echo "$b $x" | tee -a "$results"
  done
  if [ $peer = 1 ]; then
    x=$("$HERE/peers/run_liggghts.sh" "$size" | sed -n 's/.*particle_steps_per_s=\([^ ]*\).*/\1/p')
    echo "liggghts $x" | tee -a "$results"
  fi
done
python3 - "$results" <<'PY'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    name, x = line.rsplit(None, 1)
    runs.setdefault(name, []).append(float(x))
first = None
for name, xs in runs.items():
    m = statistics.median(xs)
    first = first or m
    print(f"median {m:.3e}  ratio {m / first:.3f}  ({len(xs)} runs, {min(xs):.3e}..{max(xs):.3e})  {name}")
PY
