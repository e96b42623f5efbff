#!/usr/bin/env bash
# Usage: run_smoke.sh HARNESS CORPUS SCRATCH SECONDS [-dict=FILE]
# Runs HARNESS over CORPUS (read-only) for SECONDS; new inputs go to SCRATCH. Exits non-zero on
# any finding (crash, leak, timeout > 1 s, sanitizer report): libFuzzer writes it to SCRATCH.
set -euo pipefail
harness=$1 corpus=$2 scratch=$3 seconds=$4
shift 4
mkdir -p "$scratch/new" "$scratch/findings"
exec "$harness" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$scratch/findings/" "$@" "$scratch/new" "$corpus"
