#!/bin/sh
# Small ablation of issue 4: SAC vs PER-SAC vs EP-PER-SAC, composite vs critic-only priority,
# EP rule vs fixed capacity, on obstacle_free and u_shape, seeds 1-3, 2x64 networks (the paper's
# 3x512 nets are too slow for a shared 2-core machine). Runs one at a time at low priority.
# Usage: bench/replay/ablation.sh SACNAV_BINARY OUT_DIR [VARIANT...]   (default: all seven)
set -eu
SACNAV=$1
OUT=$2
shift 2
VARIANTS=${*:-sac per-sac ep-per-sac ep-critic ep-fixed per-ua ep-critic-ua}
HERE=$(cd "$(dirname "$0")" && pwd)
SCEN=$HERE/../../scenarios/paper
mkdir -p "$OUT"
for scene in obstacle_free u_shape; do
  if [ $scene = obstacle_free ]; then episodes=60; else episodes=120; fi
  for seed in 1 2 3; do
    for variant in $VARIANTS; do
      case $variant in
        ep-critic) algo=ep-per-sac; cfg="--config $HERE/ablation/ep_scaled_critic.yaml" ;;
        ep-fixed) algo=ep-per-sac; cfg="--config $HERE/ablation/ep_fixed.yaml" ;;
        ep-per-sac) algo=ep-per-sac; cfg="--config $HERE/ablation/ep_scaled.yaml" ;;
        per-ua) algo=per-sac; cfg="--config $HERE/ablation/per_uniform_actor.yaml" ;;
        ep-critic-ua) algo=ep-per-sac; cfg="--config $HERE/ablation/ep_scaled_critic_uniform_actor.yaml" ;;
        *) algo=$variant; cfg="" ;;
      esac
      dir=$OUT/$variant/$scene/seed-$seed
      [ -f "$dir/eval.json" ] && continue
      rm -rf "$dir"
      mkdir -p "$dir"
      # shellcheck disable=SC2086
      nice -n 10 "$SACNAV" train --algo $algo $cfg --scenario "$SCEN/$scene.yaml" \
        --episodes $episodes --hidden 64,64 --seed $seed --out "$dir" --quiet \
        --eval-every 0 --checkpoint-every 0 > "$dir/stdout.txt" 2>&1
    done
  done
done
