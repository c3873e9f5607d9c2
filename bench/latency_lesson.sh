#!/usr/bin/env bash
# The report's latency lesson (section 2.6), measured: formation missions run with the
# teammates' position reports arriving 0, 1, 3 and 7 s late (mlab --fault
# teammates-latency=T; everything else on time), with the teammates from those
# reports, and from the robots' own sensors (mlab --teammates sensed: the passive
# sensing the report recommends) at the simulator's 60 m range and at 200 m; in
# process, seed 1. Prints one table per mission: mission time, robot-robot collisions,
# the formation error (mean and max distance from the robot's station) and the share of
# robot-time farther from its station than the formation's slop; with PLOT set, draws
# the errors and shares against the latency to that PNG (bench/latency_plot).
#   [BUILD=build/release] [PLOT=docs/images/latency_lesson.png] [NOISE=M] \
#     bash bench/latency_lesson.sh [mission ...]        (default: example_formation)
# A mission is a corpus demo's name (../shared/corpus/missionlab, or COHORT_CORPUS_DIR)
# or a path (missions/dogleg). NOISE is mlab's --sensor-noise (0): on every sensed
# position, reported teammates' too.
set -euo pipefail
build=${BUILD:-build/release}
corpus=${COHORT_CORPUS_DIR:-"$(dirname "$0")/../../shared/corpus/missionlab"}
noise=${NOISE:-0}
[ $# -gt 0 ] || set -- example_formation
rows=$(mktemp)
trap 'rm -f "$rows"' EXIT

for mission in "$@"; do
  script="$corpus/mlab-2.0_demos/$mission"
  [ -f "$script" ] || script="$mission"
  name=$(basename "$mission")
  echo
  echo "**$name**"
  echo
  echo "| teammates | latency s | completed | mission s | robot-robot collisions | formation error mean m | max m | out of formation |"
  echo "|---|---|---|---|---|---|---|---|"
  for series in "reported:--teammates reported" "sensed:--teammates sensed" \
                "sensed 200 m:--teammates sensed --sensor-range 200"; do
    source=${series%%:*}
    read -ra options <<<"${series#*:}"
    for latency in 0 1 3 7; do
      out=$("$build/mlab/mlab" run --inproc --quiet "${options[@]}" --sensor-noise "$noise" \
              --fault "teammates-latency=$latency" "$script" 2>/dev/null) || true
      completed=$(grep -q ' completed: ' <<<"$out" && echo yes || echo no)
      mission_s=$(sed -n 's/.* in \([0-9.]*\) s simulated.*/\1/p' <<<"$out" | tail -1)
      collisions=$(sed -n 's/.*robot-robot \([0-9]*\);.*/\1/p' <<<"$out" | tail -1)
      read -r mean max share < <(sed -n 's/.*formation error mean \([0-9.]*\) m, max \([0-9.]*\) m; out of formation \([0-9.]*\)%.*/\1 \2 \3/p' <<<"$out" | tail -1)
      echo "| $source | $latency | $completed | $mission_s | $collisions | $mean | $max | $share% |"
      printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$source" "$latency" "$completed" "$mission_s" \
        "$collisions" "$mean" "$max" "$share" >>"$rows"
    done
  done
done

if [ -n "${PLOT:-}" ]; then
  "$build/bench/latency_plot" "$rows" "$PLOT"
  echo
  echo "picture: $PLOT"
fi
