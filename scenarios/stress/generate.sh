#!/bin/sh
# Generates the out-of-distribution stress set (see README.md beside this file) into $OUT
# (default /tmp/stress): 100 worlds, 20 per kind, with family parameters outside the training
# distribution. Deterministic: the same command gives the same bytes (worlds.csv here is the
# check). Not committed as worlds (about 3 MB); never used to choose anything.
set -e
SACNAV=${SACNAV:-sacnav}
OUT=${OUT:-/tmp/stress}
mkdir -p "$OUT"
$SACNAV scenario generate --family cellular --count 20 --seed 980000 --out "$OUT/cellular-large" \
  --set cellular.columns=120 --set cellular.rows=40 > /dev/null
$SACNAV scenario generate --family cellular --count 20 --seed 981000 --out "$OUT/cellular-box" \
  --set cellular.shape=box > /dev/null
$SACNAV scenario generate --family rooms --count 20 --seed 982000 --out "$OUT/rooms-large" \
  --set rooms.width=14 --set rooms.height=10 --set rooms.columns_min=3 --set rooms.columns_max=4 \
  --set rooms.rows_min=2 --set rooms.rows_max=3 > /dev/null
$SACNAV scenario generate --family clutter --count 20 --seed 983000 --out "$OUT/clutter-dense" \
  --set clutter.width=10 --set clutter.height=8 --set clutter.density=0.2 > /dev/null
$SACNAV scenario generate --family traps --count 20 --seed 984000 --out "$OUT/traps-large" \
  --set traps.width=12 --set traps.height=8 --set traps.count_min=3 --set traps.count_max=5 > /dev/null
{
  head -n 1 "$OUT/cellular-large/worlds.csv" | sed 's/^/kind,/'
  for k in cellular-large cellular-box rooms-large clutter-dense traps-large; do
    tail -n +2 "$OUT/$k/worlds.csv" | sed "s/^/$k,/"
  done
} > "$OUT/worlds.csv"
