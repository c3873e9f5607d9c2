#!/usr/bin/env bash
# Throughput of mlab experiment: a spec of its own (a 90-degree turn with legs of 400 m,
# four AuRA scouts in process, four formations x `seeds` seeds, default 10) run into a
# fresh directory with `jobs` runs at once (default: every core). Prints the runs per
# minute and the robot-seconds simulated per wall second (each run's mission time times
# its four robots, summed, over the experiment's wall time).
#   bash bench/experiment_throughput.sh [seeds] [jobs] [build dir]
set -euo pipefail
seeds=${1:-10}
jobs=${2:-$(nproc)}
build=${3:-build/release}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat >"$dir/throughput.toml" <<SPEC
name = "throughput"
seeds = { first = 1, count = $seeds }
metrics = ["mission_time_s", "completed"]
[scenario]
kind = "turn"
length_m = 400
turn_deg = 90
[factors]
formation = ["diamond", "wedge", "line", "column"]
team_size = [4]
SPEC
start=$(date +%s.%N)
"$build/mlab/mlab" experiment "$dir/throughput.toml" --out "$dir/out" --jobs "$jobs" >/dev/null 2>&1
end=$(date +%s.%N)
awk -F, -v start="$start" -v end="$end" -v jobs="$jobs" '
  BEGIN { wall = end - start }
  NR == 1 { for (i = 1; i <= NF; i++) if ($i == "mission_time_s") col = i; next }
  { runs++; robot_s += 4 * $col }
  END {
    printf "experiment throughput: %d runs, %d at once, %.1f s wall\n", runs, jobs, wall
    printf "  %.1f runs per minute\n", 60 * runs / wall
    printf "  %.0f robot-seconds simulated per wall second\n", robot_s / wall
  }' "$dir/out/runs.csv"
