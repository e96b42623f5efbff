#!/usr/bin/env bash
# The generalist evaluation of docs/GENERALIZATION.md: DWA, APF and each given policy on the
# fixed test set (scenarios/test: 200 generated worlds, their own start/goal pair + 2 sampled
# pairs each) and on the seven paper scenes (their pair + 50 sampled pairs each), seed 1000;
# policies also with --global-plan shortest (PLANS below). Results: OUT/<name>-<set>[-plan]/eval.json; tables
# with tools/generalization.py table.
#   tools/evaluate-generalization.sh runs/eval models/generalist.sacnav models/generalist-paper-obs.sacnav
# PLANNERS="" skips the classical baselines (default "dwa apf"); SACNAV names the binary;
# SHIELD=FILE evaluates everything behind the safety shield of that eval config (e.g.
# configs/eval/shield.yaml), results under <name>-<file name>-<set> (e.g. -shield-, -deploy-).
# PLANNER_SENSOR=POLICY runs DWA/APF with that policy file's lidar (sacnav eval --sensor-of), results
# under <planner>-<policy name>-sensor-... (e.g. dwa-generalist-sensor-deploy-test-plan).
set -euo pipefail
out=${1:?usage: tools/evaluate-generalization.sh OUT [POLICY...]}
shift
S=${SACNAV:-build/release/apps/sacnav}
env_config=configs/eval/env.yaml
run() {  # name set tag args...
  local name=$1 set=$2 tag=$3
  shift 3
  local folder sampled
  case $set in
    test) folder=scenarios/test sampled=2 ;;
    paper) folder=scenarios/paper sampled=50 ;;
  esac
  local dir=$out/$name${SHIELD:+-$(basename "$SHIELD" .yaml)}-$set$tag
  [ -f "$dir/eval.json" ] && return 0
  nice -n 8 "$S" eval "$@" ${SHIELD:+--eval-config "$SHIELD"} --scenario "$folder" --episodes 1 --sampled $sampled --seed 1000 \
    --env-config $env_config --no-trajectories --out "$dir" > "$dir.log"
}
# PLANS: the global-plan modes for policies (default "none shortest"; explored: a plan on what the
# scans have shown, results <name>-<set>-explored); PLANNER_PLANS the same for DWA/APF (default
# "none").
tag_of() {
  case $1 in none) echo "" ;; shortest) echo "-plan" ;; *) echo "-$1" ;; esac
}
mkdir -p "$out"
for planner in ${PLANNERS-dwa apf}; do
  for set in test paper; do
    for mode in ${PLANNER_PLANS:-none}; do
      run $planner${PLANNER_SENSOR:+-$(basename "$PLANNER_SENSOR" .sacnav)-sensor} $set \
        "$(tag_of $mode)" --planner $planner --global-plan $mode \
        ${PLANNER_SENSOR:+--sensor-of "$PLANNER_SENSOR"}
    done
  done
done
for policy in "$@"; do
  name=$(basename "$policy" .sacnav)
  for set in test paper; do
    for mode in ${PLANS:-none shortest}; do
      run "$name" $set "$(tag_of $mode)" --policy "$policy" --global-plan $mode
    done
  done
done
