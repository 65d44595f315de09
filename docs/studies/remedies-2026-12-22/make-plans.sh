#!/bin/bash
# Writes the plan files of issue 27's ablations on the tuning realisations (the ring with scenario seed 2, the
# intersection's realisation 1; LEARNER.md "The fair tuning protocol"), each job 3 training seeds:
#   <dataset>.plan            round 1: each remedy alone, GAIL, 50 iterations
#   <dataset>-baselines.plan  the baselines' share of the tuning budget (BC's epochs and rate, CFM's draws and moves)
#   <dataset>-round2.plan     round 2: around the weak discriminator, the strongest single lever on the ring
#   <dataset>-imin.plan       ImIn-GAIL's variants
set -euo pipefail
cd "$(dirname "$0")"
ring_expert="expert tune-ring --scenario ring --driver idm --seed 2 --idm-spread 0.1 --idm-noise 0.3"
ring_flags="--scenario ring --scenario-seed 2"
intersection_expert="expert tune-intersection --scenario intersection --driver cityflow --realisation 1"
intersection_flags="--scenario intersection --realisation 1"

# plan <file> <expert line> <expert folder> <scenario flags> <method> <label prefix> <skip label> <variant>...
# (a variant is "label|train flags"; every job trains 50 iterations unless its flags say otherwise; $curve is added
# to every job's flags)
curve=""
iterations=50
plan() {
  local file=$1 expert=$2 folder=$3 flags=$4 method=$5 prefix=$6 skip=$7
  shift 7
  echo "$expert" > "$file"
  for v in "$@"; do
    local label=${v%%|*} train=${v#*|}
    [ "$label" = "$skip" ] && continue
    for seed in 1 2 3; do
      echo "$prefix$label $folder $method $seed $flags -- --iterations $iterations${train:+ $train}$curve" >> "$file"
    done
  done
}
both() {  # <name suffix> <method> <label prefix> <ring's skip label> <variant>...
  local suffix=$1 method=$2 prefix=$3 skip=$4
  shift 4
  plan "ring$suffix.plan" "$ring_expert" tune-ring "$ring_flags" "$method" "$prefix" "$skip" "$@"
  plan "intersection$suffix.plan" "$intersection_expert" tune-intersection "$intersection_flags" "$method" \
    "$prefix" none "$@"
}

both "" gail "" bootstrap-exits \
  "design|" \
  "weak-d|--discriminator-epochs 1 --discriminator-lr 0.0001" \
  "d-steps16|--discriminator-steps 16 --discriminator-batch 256 --discriminator-lr 0.0003" \
  "d-steps16-replay4|--discriminator-steps 16 --discriminator-batch 256 --discriminator-lr 0.0003 --discriminator-replay 4" \
  "d-freeze0.9|--discriminator-freeze 0.9" \
  "gp10|--gradient-penalty 10" \
  "entropy1e-3|--discriminator-entropy 0.001" \
  "wgan-gp2|--wasserstein-critic --gradient-penalty 2" \
  "obs-matched|--observation-matched" \
  "obs-matched-rewards|--observation-matched --sighted-rewards" \
  "logit-reward|--logit-reward" \
  "bootstrap-exits|--bootstrap-exits" \
  "warm-start50|--warm-start-epochs 50" \
  "policy-steps3|--policy-steps 3"

# The baselines, with their own budgets in the flags (the last --iterations wins).
baselines=()
for epochs in 50 200; do
  for lr in 0.0001 0.001 0.003; do baselines+=("bc-e$epochs-lr$lr|--iterations $epochs --bc-lr $lr"); done
done
for f in ring intersection; do
  expert_var=${f}_expert flags_var=${f}_flags
  echo "${!expert_var}" > "$f-baselines.plan"
  for seed in 1 2 3; do
    for v in "${baselines[@]}"; do
      echo "${v%%|*} tune-$f bc $seed ${!flags_var} -- ${v#*|}" >> "$f-baselines.plan"
    done
    for draws in 100 300; do echo "cfm-rs-d$draws tune-$f cfm-rs $seed ${!flags_var} -- --iterations $draws" >> "$f-baselines.plan"; done
    for moves in 30 100; do echo "cfm-ts-m$moves tune-$f cfm-ts $seed ${!flags_var} -- --iterations $moves" >> "$f-baselines.plan"; done
  done
done

weak="--discriminator-epochs 1 --discriminator-lr 0.0001"
both -round2 gail "" none \
  "weak-d-lr3e-5|--discriminator-epochs 1 --discriminator-lr 0.00003" \
  "weak-d-e2|--discriminator-epochs 2 --discriminator-lr 0.0001" \
  "weak-d-steps64|--discriminator-steps 64 --discriminator-lr 0.0001" \
  "weak-d+freeze0.9|$weak --discriminator-freeze 0.9" \
  "weak-d+entropy1e-3|$weak --discriminator-entropy 0.001" \
  "weak-d+obs-rewards|$weak --observation-matched --sighted-rewards" \
  "weak-d+logit|$weak --logit-reward" \
  "weak-d+warm50|$weak --warm-start-epochs 50" \
  "weak-d+psteps3|$weak --policy-steps 3" \
  "weak-d+gp10|$weak --gradient-penalty 10"

# From here on every job records a learning curve (every 5 iterations; the models' bytes do not change).
curve=" --curve-every 5"
both -imin imin-gail imin- none \
  "paper|" \
  "stopgrad|--stop-discrimination-gradient" \
  "indnet-e1|--indnet-epochs 1" \
  "stopgrad+indnet-e1|--stop-discrimination-gradient --indnet-epochs 1" \
  "stopgrad+symmetric|--stop-discrimination-gradient --symmetric-generated" \
  "stopgrad+symmetric+sighted-rewards|--stop-discrimination-gradient --symmetric-generated --sighted-rewards" \
  "stopgrad+indnet-e1+symmetric|--stop-discrimination-gradient --indnet-epochs 1 --symmetric-generated" \
  "stopgrad+warm50|--stop-discrimination-gradient --warm-start-epochs 50"

# Round 3: observation matching with its reward matched, on a behavioural-cloning start (BC's best rate, 1e-4), with a weak or the DESIGN
# discriminator and with bootstrapped exits (the intersection's survival bias).
obs="--observation-matched --sighted-rewards"
both -round3 gail "" bootstrap-exits+obs-rewards \
  "obs-rewards+warm50|$obs --warm-start-epochs 50 --warm-start-lr 0.0001" \
  "obs-rewards+warm50+weak-d|$obs --warm-start-epochs 50 --warm-start-lr 0.0001 $weak" \
  "bootstrap-exits+obs-rewards|$obs --bootstrap-exits" \
  "obs-rewards+warm50+bootstrap|$obs --warm-start-epochs 50 --warm-start-lr 0.0001 --bootstrap-exits" \
  "obs-matched+logit|--observation-matched --logit-reward" \
  "obs-matched+bootstrap-exits|--observation-matched --bootstrap-exits" \
  "obs-rewards+freeze0.9|$obs --discriminator-freeze 0.9"

# LA 1x4 and Hangzhou 4x4 (realisation 1 of their flow files under the 2019 rules, the signals cameras): the DESIGN
# settings, the best of the ring and of the intersection, and the baselines at their best settings there. Hangzhou
# trains 25 iterations, as in the experiment.
gail_variants=(
  "design|"
  "weak-d|$weak"
  "obs-rewards+warm50|$obs --warm-start-epochs 50 --warm-start-lr 0.0001"
  "obs-matched|--observation-matched"
)
la_expert="expert tune-la --scenario la_1x4 --driver cityflow --cityflow-version 2019 --duration 300 --realisation 1"
la_flags="--scenario la_1x4 --cityflow-version 2019 --realisation 1"
hz_expert="expert tune-hz --scenario hangzhou_4x4 --driver cityflow --cityflow-version 2019 --duration 500 --realisation 1"
hz_flags="--scenario hangzhou_4x4 --cityflow-version 2019 --realisation 1"
plan la.plan "$la_expert" tune-la "$la_flags" gail "" none "${gail_variants[@]}"
iterations=25
plan hz.plan "$hz_expert" tune-hz "$hz_flags" gail "" none "${gail_variants[@]}"
iterations=50
for f in la hz; do
  expert_var=${f}_expert flags_var=${f}_flags
  echo "${!expert_var}" > "$f-baselines.plan"
  for seed in 1 2 3; do
    for epochs in 50 200; do echo "bc-e$epochs-lr0.0001 tune-$f bc $seed ${!flags_var} -- --iterations $epochs --bc-lr 0.0001" >> "$f-baselines.plan"; done
    echo "cfm-rs-d100 tune-$f cfm-rs $seed ${!flags_var} -- --iterations 100" >> "$f-baselines.plan"
  done
done

# ImIn-GAIL round 2: the stopped gradient on a BC start (BC's rate), with a weaker discriminator module (its own
# rate; the interpolator keeps 1e-4) and with sighted rewards.
istart="--stop-discrimination-gradient --warm-start-epochs 50 --warm-start-lr 0.0001"
both -imin-round2 imin-gail imin- none \
  "stopgrad+warm50lr1e-4|$istart" \
  "stopgrad+warm50lr1e-4+dlr1e-5|$istart --indnet-discriminator-lr 0.00001" \
  "stopgrad+warm50lr1e-4+dlr1e-5+sighted-rewards|$istart --indnet-discriminator-lr 0.00001 --sighted-rewards" \
  "stopgrad+dlr1e-5|--stop-discrimination-gradient --indnet-discriminator-lr 0.00001" \
  "stopgrad+symmetric+dlr1e-5|--stop-discrimination-gradient --symmetric-generated --indnet-discriminator-lr 0.00001"

# Longer training of the intersection's best: its curves still fall at iteration 50.
iterations=150
plan intersection-long.plan "$intersection_expert" tune-intersection "$intersection_flags" gail "long150-" none \
  "weak-d+obs-rewards|$weak $obs" \
  "obs-rewards+warm50+weak-d|$obs --warm-start-epochs 50 --warm-start-lr 0.0001 $weak"
iterations=50

# The policy keeping to stop lines (--policy-stop-lines, in training and evaluation alike), as CFM's Krauss and the
# expert do: the learned methods on the intersection and LA with it.
stop_plan() {  # <file> <expert line> <folder> <flags>
  local file=$1 expert=$2 folder=$3 flags="$4 --policy-stop-lines"
  plan "$file" "$expert" "$folder" "$flags" gail "stop-lines+" none "design|" "weak-d+obs-rewards|$weak $obs" \
    "obs-rewards+warm50+weak-d|$obs --warm-start-epochs 50 --warm-start-lr 0.0001 $weak"
  for seed in 1 2 3; do
    echo "stop-lines+bc-e50-lr0.0001 $folder bc $seed $flags -- --iterations 50 --bc-lr 0.0001" >> "$file"
    echo "stop-lines+imin-stopgrad+warm50 $folder imin-gail $seed $flags -- --iterations 50 --stop-discrimination-gradient --warm-start-epochs 50 --warm-start-lr 0.0001$curve" >> "$file"
  done
}
stop_plan intersection-stop-lines.plan "$intersection_expert" tune-intersection "$intersection_flags"
stop_plan la-stop-lines.plan "$la_expert" tune-la "$la_flags"

# Round 4 (2026-12-23), every run with the policy stop lines (the strict protocol from now on, LEARNER.md): the
# settings of each method not yet measured with them on the intersection, LA and Hangzhou, and the ring's chosen
# and DESIGN settings again with learning curves. Every job records a curve.
imin_stop_variants=(
  "imin-paper|"
  "imin-stopgrad+indnet-e1|--stop-discrimination-gradient --indnet-epochs 1"
  "imin-stopgrad+symmetric|--stop-discrimination-gradient --symmetric-generated"
  "imin-stopgrad+dlr1e-5|--stop-discrimination-gradient --indnet-discriminator-lr 0.00001"
)
plan intersection-imin-stop-lines.plan "$intersection_expert" tune-intersection \
  "$intersection_flags --policy-stop-lines" imin-gail "stop-lines+" none "${imin_stop_variants[@]}"
for seed in 1 2 3; do
  echo "stop-lines+bc-e200-lr0.0001 tune-intersection bc $seed $intersection_flags --policy-stop-lines -- --iterations 200 --bc-lr 0.0001" >> intersection-imin-stop-lines.plan
done
plan la-stop-lines-round2.plan "$la_expert" tune-la "$la_flags --policy-stop-lines" imin-gail "stop-lines+" none \
  "imin-paper|" "imin-stopgrad+dlr1e-5|--stop-discrimination-gradient --indnet-discriminator-lr 0.00001"
for seed in 1 2 3; do
  echo "stop-lines+bc-e200-lr0.0001 tune-la bc $seed $la_flags --policy-stop-lines -- --iterations 200 --bc-lr 0.0001" >> la-stop-lines-round2.plan
done
iterations=25
plan hz-stop-lines-gail.plan "$hz_expert" tune-hz "$hz_flags --policy-stop-lines" gail "stop-lines+" none "design|" \
  "obs-rewards+warm50+weak-d|$obs --warm-start-epochs 50 --warm-start-lr 0.0001 $weak"
plan hz-stop-lines-imin.plan "$hz_expert" tune-hz "$hz_flags --policy-stop-lines" imin-gail "stop-lines+" none \
  "imin-paper|" "imin-stopgrad+warm50|--stop-discrimination-gradient --warm-start-epochs 50 --warm-start-lr 0.0001"
for seed in 1 2 3; do
  echo "stop-lines+bc-e50-lr0.0001 tune-hz bc $seed $hz_flags --policy-stop-lines -- --iterations 50 --bc-lr 0.0001" >> hz-stop-lines-gail.plan
done
iterations=50
plan ring-curves.plan "$ring_expert" tune-ring "$ring_flags" gail "curves+" none "design|" "weak-d|$weak"
plan ring-curves-imin.plan "$ring_expert" tune-ring "$ring_flags" imin-gail "curves+" none "imin-paper|" \
  "imin-stopgrad+dlr1e-5|--stop-discrimination-gradient --indnet-discriminator-lr 0.00001"

# BC's whole share of the tuning budget again with the stop lines (epochs 50, 200; rates 1e-4, 1e-3, 3e-3), on the
# three networks with signals.
for f in intersection la hz; do
  expert_var=${f}_expert flags_var=${f}_flags
  echo "${!expert_var}" > "$f-bc-stop-lines.plan"
  for seed in 1 2 3; do
    for epochs in 50 200; do
      for lr in 0.0001 0.001 0.003; do
        echo "stop-lines+bc-e$epochs-lr$lr tune-$f bc $seed ${!flags_var} --policy-stop-lines -- --iterations $epochs --bc-lr $lr" >> "$f-bc-stop-lines.plan"
      done
    done
  done
done

# The calibrations' share of the tuning budget on LA and Hangzhou as on the ring and the intersection.
for f in la hz; do
  expert_var=${f}_expert flags_var=${f}_flags
  echo "${!expert_var}" > "$f-cfm.plan"
  for seed in 1 2 3; do
    echo "cfm-rs-d300 tune-$f cfm-rs $seed ${!flags_var} -- --iterations 300" >> "$f-cfm.plan"
    for moves in 30 100; do echo "cfm-ts-m$moves tune-$f cfm-ts $seed ${!flags_var} -- --iterations $moves" >> "$f-cfm.plan"; done
  done
done
