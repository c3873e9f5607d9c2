#!/usr/bin/env bash
# Lockstep over LCM with N robot processes (default 32) for TICKS ticks (default 10,000):
# ticks per second, missed commands, perceptions sent again, the perception-to-command
# latency (p50/p99) the simulator measures, and the traffic per tick (udp_tap.py counts
# what a socket on each port receives). Loopback multicast with ttl=0: nothing leaves
# the machine.
#   bash bench/lockstep_processes.sh [N] [build dir] [TICKS]
set -euo pipefail
n=${1:-32}
build=${2:-build/release}
ticks=${3:-10000}
here="$(dirname "$0")"
corpus=${COHORT_CORPUS_DIR:-"$here/../../shared/corpus/missionlab"}
group=239.255.76.67
port=$((20000 + $$ % 10000))
url="udpm://$group:$port?ttl=0"
max_time=$(awk -v t="$ticks" 'BEGIN { print t / 10 }')  # the control rate is 10 Hz
out=$(mktemp)
tap_out=$(mktemp)
trap 'rm -f "$out" "$tap_out"' EXIT
# The run's port and the robots' link ports (docs/messages.md: port + 1 + id).
python3 "$here/udp_tap.py" "$group" "$port" "$((n + 1))" >"$tap_out" &
tap=$!
until grep -q ready "$tap_out"; do sleep 0.1; done
"$build/sim/simserver" "$corpus/mlab-2.0_demos/example_formation.ovl" --start PP-Charlie --goal PP-Delta \
  --robots "$n" --formation none --start-spacing 20 --max-time "$max_time" --linger "$max_time" --lcm-url "$url" \
  --quiet >"$out" &
server=$!
pids=()
for ((i = 0; i < n; i++)); do
  "$build/robots/formation_robot" --id "$i" --lcm-url "$url" --seed "$((1 + i))" >/dev/null 2>&1 &
  pids+=($!)
done
wait "$server" || true
for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
kill -TERM "$tap"
wait "$tap" || true
cat "$out"
echo "load average after the run: $(cut -d' ' -f1-3 /proc/loadavg)"
ran=$(sed -n 's/.*(\([0-9]*\) ticks).*/\1/p' "$out")
awk -v n="$n" -v port="$port" -v ticks="$ran" '
  $1 == port { team_m = $2; team_b = $3 }
  $1 > port && NF == 3 { link_m += $2; link_b += $3 }
  END {
    if (ticks == 0) exit
    # Every socket on a port gets every datagram of it: the run port reaches the n robots
    # and the server, robot i link port reaches robot i and the server.
    per_m = (team_m + link_m / n) / ticks; per_b = (team_b + link_b / n) / ticks
    all_m = ((n + 1) * team_m + 2 * link_m) / ticks; all_b = ((n + 1) * team_b + 2 * link_b) / ticks
    printf "traffic per tick: a robot process receives %.1f messages, %.0f bytes; all %d processes %.0f messages, %.0f bytes\n",
      per_m, per_b, n + 1, all_m, all_b
  }' "$tap_out"
