#!/bin/bash
# What the policy class can do with full supervision (not a method of the tables): BC trained on the tuning
# realisation's *dense* points (its dense.csv given as the sightings), with the policy stop lines, evaluated
# against the same realisation. Needs the experts made by tools/ablation-study in <work>/<dataset>/tune-<dataset>.
#   usage: dense-bc.sh <work folder> [imin binary]   (prints dataset,lr,seed,rmse_pos_km,rmse_time_s)
set -euo pipefail
work=$(realpath "$1")
imin=$(realpath "${2:-build/release/apps/imin/imin}")
declare -A flags=(
  [intersection]="--scenario intersection --realisation 1"
  [la]="--scenario la_1x4 --cityflow-version 2019 --realisation 1"
  [hz]="--scenario hangzhou_4x4 --cityflow-version 2019 --realisation 1"
)
echo "dataset,lr,seed,rmse_pos_km,rmse_time_s"
for d in intersection la hz; do
  expert=$work/$d/tune-$d
  [ -f "$expert/dense.csv" ] || continue
  dense=$work/dense-bc/$d
  mkdir -p "$dense"
  cp "$expert/dense.csv" "$dense/dense.csv"
  cp "$expert/dense.csv" "$dense/sparse.csv"
  for lr in 0.0001 0.001; do
    for seed in 1 2 3; do
      model=$dense/bc-$lr-$seed.imn
      "$imin" train --method bc ${flags[$d]} --policy-stop-lines --expert "$dense" --seed $seed --iterations 50 \
        --bc-lr $lr --out "$model" > /dev/null 2>&1
      "$imin" eval --model "$model" ${flags[$d]} --policy-stop-lines --expert "$expert" --json |
        sed "s/.*\"rmse_pos_km\":\([^,]*\).*\"rmse_time_s\":\([^,]*\).*/$d,$lr,$seed,\1,\2/"
    done
  done
done
