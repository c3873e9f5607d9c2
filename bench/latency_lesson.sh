#!/usr/bin/env bash
# The report's latency lesson (section 2.6), measured: a formation mission run with the
# teammates' position reports arriving 0, 1, 3 and 7 s late (mlab --fault
# teammates-latency=T; everything else on time), in process, seed 1. Prints one row per
# latency: mission time, robot-robot collisions, the formation error (mean and max
# distance from the robot's station) and the share of robot-time farther from its
# station than the formation's slop.
#   bash bench/latency_lesson.sh [mission] [build dir]
set -euo pipefail
mission=${1:-example_formation}
build=${2:-build/release}
corpus=${COHORT_CORPUS_DIR:-"$(dirname "$0")/../../shared/corpus/missionlab"}
script="$corpus/mlab-2.0_demos/$mission"
[ -f "$script" ] || script="$mission"  # a path: a mission of one's own (missions/dogleg)

echo "| latency s | completed | mission s | robot-robot collisions | formation error mean m | max m | out of formation |"
echo "|---|---|---|---|---|---|---|"
for latency in 0 1 3 7; do
  out=$("$build/mlab/mlab" run --inproc --quiet --fault "teammates-latency=$latency" "$script" 2>/dev/null) || true
  completed=$(grep -q ' completed: ' <<<"$out" && echo yes || echo no)
  mission_s=$(sed -n 's/.* in \([0-9.]*\) s simulated.*/\1/p' <<<"$out" | tail -1)
  collisions=$(sed -n 's/.*robot-robot \([0-9]*\);.*/\1/p' <<<"$out" | tail -1)
  read -r mean max share < <(sed -n 's/.*formation error mean \([0-9.]*\) m, max \([0-9.]*\) m; out of formation \([0-9.]*\)%.*/\1 \2 \3/p' <<<"$out" | tail -1)
  echo "| $latency | $completed | $mission_s | $collisions | $mean | $max | $share% |"
done
