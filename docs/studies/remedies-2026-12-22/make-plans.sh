#!/bin/bash
# Writes the plan files of issue 27's first ablation (each remedy alone, GAIL, 3 seeds, 50 iterations) on the
# tuning realisations: the ring with scenario seed 2 and the intersection's realisation 1.
set -euo pipefail
cd "$(dirname "$0")"
variants=(
  "design|"
  "weak-d|--discriminator-epochs 1 --discriminator-lr 0.0001"
  "d-steps16|--discriminator-steps 16 --discriminator-batch 256 --discriminator-lr 0.0003"
  "d-steps16-replay4|--discriminator-steps 16 --discriminator-batch 256 --discriminator-lr 0.0003 --discriminator-replay 4"
  "d-freeze0.9|--discriminator-freeze 0.9"
  "gp10|--gradient-penalty 10"
  "entropy1e-3|--discriminator-entropy 0.001"
  "wgan-gp2|--wasserstein-critic --gradient-penalty 2"
  "obs-matched|--observation-matched"
  "obs-matched-rewards|--observation-matched --sighted-rewards"
  "logit-reward|--logit-reward"
  "bootstrap-exits|--bootstrap-exits"
  "warm-start50|--warm-start-epochs 50"
  "policy-steps3|--policy-steps 3"
)
write() {  # <file> <expert line> <expert folder> <scenario flags> <skip-label>
  local file=$1 expert=$2 folder=$3 flags=$4 skip=$5
  echo "$expert" > "$file"
  for v in "${variants[@]}"; do
    local label=${v%%|*} train=${v#*|}
    [ "$label" = "$skip" ] && continue
    for seed in 1 2 3; do echo "$label $folder gail $seed $flags -- --iterations 50${train:+ $train}" >> "$file"; done
  done
}
write ring.plan "expert tune-ring --scenario ring --driver idm --seed 2 --idm-spread 0.1 --idm-noise 0.3" tune-ring \
  "--scenario ring --scenario-seed 2" bootstrap-exits
write intersection.plan "expert tune-intersection --scenario intersection --driver cityflow --realisation 1" \
  tune-intersection "--scenario intersection --realisation 1" none

# The baselines with the same tuning budget on the same realisations: BC's epochs and learning rate, CFM-RS's
# draws and CFM-TS's moves.
baselines() {  # <file> <expert line> <expert folder> <scenario flags>
  local file=$1 expert=$2 folder=$3 flags=$4
  echo "$expert" > "$file"
  for seed in 1 2 3; do
    for epochs in 50 200; do
      for lr in 0.0001 0.001 0.003; do
        echo "bc-e$epochs-lr$lr $folder bc $seed $flags -- --iterations $epochs --bc-lr $lr" >> "$file"
      done
    done
    for draws in 100 300; do echo "cfm-rs-d$draws $folder cfm-rs $seed $flags -- --iterations $draws" >> "$file"; done
    for moves in 30 100; do echo "cfm-ts-m$moves $folder cfm-ts $seed $flags -- --iterations $moves" >> "$file"; done
  done
}
baselines ring-baselines.plan "expert tune-ring --scenario ring --driver idm --seed 2 --idm-spread 0.1 --idm-noise 0.3" \
  tune-ring "--scenario ring --scenario-seed 2"
baselines intersection-baselines.plan \
  "expert tune-intersection --scenario intersection --driver cityflow --realisation 1" tune-intersection \
  "--scenario intersection --realisation 1"
