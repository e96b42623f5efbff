#!/bin/sh
# Regenerates scenarios/test-dynamic (see its README).
set -e
SACNAV=${SACNAV:-sacnav}
OUT=${OUT:-scenarios/test-dynamic}
TMP=$(mktemp -d)
for spec in "cellular 16 950000" "clutter 16 951000" "traps 12 952000" "rooms 12 953000" "mixed 4 954000"; do
  set -- $spec
  i=0
  while [ $i -lt $2 ]; do
    seed=$(($3 + i)); moving=$((3 + i % 4))
    $SACNAV scenario generate --family $1 --count 1 --seed $seed --moving $moving --out $TMP/$1-$seed > /dev/null
    cp $TMP/$1-$seed/$1-$seed.yaml $OUT/
    tail -n 1 $TMP/$1-$seed/worlds.csv | sed "s/\$/,$moving/" >> $TMP/rows.csv
    i=$((i + 1))
  done
done
{ head -n 1 $TMP/cellular-950000/worlds.csv | sed 's/$/,moving/'; cat $TMP/rows.csv; } > $OUT/worlds.csv
rm -rf $TMP
