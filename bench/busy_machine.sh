#!/usr/bin/env bash
# grainwave-bench on a busy machine: with one competing process keeping a core busy, each build's
# --threads 2 figure against its own --threads 1 figure, interleaved (round after round: every
# build at 1 then 2 threads). Issue 25: 2 threads must stay ≥ 0.9× of 1 thread.
# Usage: bench/busy_machine.sh [--rounds R] [--size 4500|50000] [--idle] BENCH...
#   --idle: the same without the competing process (what passive waiting costs on an idle box).
# Env: PACKINGS (default bench/data).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
PACKINGS=${PACKINGS:-$HERE/data}
rounds=5 size=4500 busy=1
benches=()
while [ $# -gt 0 ]; do
  case $1 in
    --rounds) rounds=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --idle) busy=0; shift ;;
    -*) echo "busy_machine.sh: unknown option $1 (allowed: --rounds --size --idle)" >&2; exit 2 ;;
    *) benches+=("$1"); shift ;;
  esac
done
[ ${#benches[@]} -gt 0 ] || { echo "busy_machine.sh: no program to run" >&2; exit 2; }
pack=$PACKINGS/pack_$size.txt
[ -f "$pack" ] || { echo "busy_machine.sh: no packing $pack (set PACKINGS)" >&2; exit 1; }
results=$(mktemp)
competitor=
cleanup() { [ -n "$competitor" ] && kill "$competitor" 2>/dev/null; rm -f "$results"; }
trap cleanup EXIT
if [ $busy = 1 ]; then
  yes >/dev/null &
  competitor=$!
fi
for ((r = 1; r <= rounds; ++r)); do
  for b in "${benches[@]}"; do
    for t in 1 2; do
      json=$("$b" engine --law hertz-mindlin --packing "$pack" --steps 1000 --threads $t --json)
      x=$(python3 -c 'import json, sys; print(json.load(sys.stdin)["particle_steps_per_s"])' \
          <<<"$json")
      echo "$b $t $x" | tee -a "$results"
    done
  done
done
python3 - "$results" <<'PY'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    name, threads, x = line.rsplit(None, 2)
    runs.setdefault(name, {}).setdefault(threads, []).append(float(x))
for name, by in runs.items():
    one, two = statistics.median(by["1"]), statistics.median(by["2"])
    print(f"threads 1 {one:.3e}  threads 2 {two:.3e}  2/1 {two / one:.3f}  "
          f"({len(by['1'])} rounds)  {name}")
PY
