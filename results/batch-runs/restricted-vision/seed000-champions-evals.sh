#!/bin/bash
# Issue 37: seed-000's 36 final champions and the three baselines, 2000 games each (seed 7),
# at 360 and 90 degrees, on the pinned build 946e490; the champions as trained (their keys).
T=/work/pinned-946e490/build/testbed
out=/work/champs/evals.jsonl
: > $out
for va in 360 90; do
  for b in random always-hold hand-coded; do
    for prof in v15 v19; do
      r=$($T keepaway eval --policy $b --episodes 2000 --seed 7 --set keepaway.visible_angle=$va --set keepaway.profile=$prof --json | tr -d "\n")
      echo "{\"who\":\"$b\",\"profile\":\"$prof\",\"va\":$va,\"r\":$r}" >> $out
    done
  done
  for d in /work/champs/*/; do
    n=$(basename $d)
    f=$(python3 -c "import json;print(json.load(open('$d/summary.json'))['final_champion']['file'])")
    r=$($T keepaway eval --policy $d/$f --episodes 2000 --seed 7 --set keepaway.visible_angle=$va --json | tr -d "\n")
    echo "{\"who\":\"$n\",\"va\":$va,\"r\":$r}" >> $out
  done
done
echo done
