#!/usr/bin/env bash
# Wall time of a whole corpus mission run by mlab in lockstep (default
# example_formation: 13 steps, 4 scouts, about 2,000 s of simulated time), in process
# and with one robot process per robot over LCM (loopback multicast, ttl=0). Each mode
# runs `runs` times (default 5); prints every run and the median, and checks that both
# modes gave the same trajectory hash.
#   bash bench/mlab_missions.sh [mission] [runs] [build dir]
set -euo pipefail
mission=${1:-example_formation}
runs=${2:-5}
build=${3:-build/release}
corpus=${COHORT_CORPUS_DIR:-"$(dirname "$0")/../../shared/corpus/missionlab"}
script="$corpus/mlab-2.0_demos/$mission"
url="udpm://239.255.76.67:17698?ttl=0"
extra=()
[ "$mission" = example_multi ] && extra=(--robot desotorobot=ROBOT)

median() { sort -n | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

declare -A hashes
for mode in inproc processes; do
  times=()
  for ((i = 1; i <= runs; i++)); do
    if [ "$mode" = inproc ]; then args=(--inproc); else args=(--lcm-url "$url"); fi
    out=$("$build/mlab/mlab" run --quiet "${args[@]}" "${extra[@]}" "$script" 2>/dev/null) || true
    wall=$(sed -n 's/.*, \([0-9.]*\) s wall.*/\1/p' <<<"$out" | tail -1)
    sim=$(sed -n 's/.* in \([0-9.]*\) s simulated (\([0-9]*\) ticks).*/\1 s, \2 ticks/p' <<<"$out" | tail -1)
    hashes[$mode]=$(sed -n 's/.*trajectory hash \([0-9a-f]*\).*/\1/p' <<<"$out" | tail -1)
    echo "$mission $mode run $i: $wall s wall ($sim simulated)"
    times+=("$wall")
  done
  printf '%s\n' "${times[@]}" | median | xargs printf "$mission $mode: median %s s wall over $runs runs\n"
done
if [ "${hashes[inproc]}" = "${hashes[processes]}" ]; then
  echo "$mission: the same trajectory hash in both modes (${hashes[inproc]})"
else
  echo "$mission: hashes differ: in process ${hashes[inproc]}, processes ${hashes[processes]}" >&2
  exit 1
fi
