#!/bin/bash
# Issue 37 learning runs on the pinned build 946e490: SBB and Sarsa, quick and standard,
# at 360 and 90 degrees, seed 1. Each run is skipped if its summary exists; resumed if started.
cd /work/pinned-946e490
T=build/testbed
for cfg in quick quick-sarsa keepaway-sarsa keepaway-sbb; do
  for va in 360 90; do
    out=/work/vision-runs-946e490/$cfg-va$va
    if [ -f $out/summary.json ]; then continue; fi
    if [ -d $out ]; then nice $T train --resume $out --threads 2 --quiet
    else nice $T train assets/experiments/$cfg.toml --seed 1 --threads 2 --out $out --set keepaway.visible_angle=$va --quiet; fi
    echo "$cfg va$va rc=$? $(date -u +%H:%M:%S)"
  done
done
echo done
