#!/usr/bin/env bash
# Lockstep over LCM with N robot processes (default 32): ticks per second and the
# perception-to-command latency (p50/p99) the simulator measures. Loopback multicast
# with ttl=0: nothing leaves the machine.
#   bash bench/lockstep_processes.sh [N] [build dir]
set -euo pipefail
n=${1:-32}
build=${2:-build/release}
corpus=${COHORT_CORPUS_DIR:-"$(dirname "$0")/../../shared/corpus/missionlab"}
url="udpm://239.255.76.67:17699?ttl=0"
"$build/sim/simserver" "$corpus/mlab-2.0_demos/example_formation.ovl" --start PP-Charlie --goal PP-Delta \
  --robots "$n" --formation none --start-spacing 20 --max-time 60 --linger 60 --lcm-url "$url" --quiet &
server=$!
pids=()
for ((i = 0; i < n; i++)); do
  "$build/robots/formation_robot" --id "$i" --lcm-url "$url" --seed "$((1 + i))" >/dev/null 2>&1 &
  pids+=($!)
done
wait "$server" || true
for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
