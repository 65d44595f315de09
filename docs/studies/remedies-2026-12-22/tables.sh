#!/bin/bash
# Prints the ablation tables of docs/LEARNER.md ("The ablation on the tuning realisations") from the committed
# results CSVs of this folder.
set -euo pipefail
cd "$(dirname "$0")"
pairs=../../../tools/study-pairs
R=ring-results.csv I=intersection-results.csv
echo "**Round 1: each remedy alone** (design: DESIGN.md's GAIL; weak-d: 1 epoch at lr 1e-4; d-steps16: 16 steps of"
echo "256 at 3e-4; the ring has no exits, so bootstrapped exits are not run there):"
echo
$pairs $R $I '^(design|weak-d|d-steps16|d-steps16-replay4|d-freeze0.9|gp10|entropy1e-3|wgan-gp2|obs-matched|obs-matched-rewards|logit-reward|bootstrap-exits|warm-start50|policy-steps3)$'
echo
echo "**The baselines' share of the tuning budget** (BC: epochs and learning rate; CFM-RS: draws; CFM-TS: moves):"
echo
$pairs $R $I '^(bc-|cfm-)'
echo
echo "**Round 2: around the weak discriminator** (the ring's strongest single lever), each other remedy added to it:"
echo
$pairs $R $I '^(weak-d-|weak-d\+)'
if grep -q '^obs-rewards+\|^obs-matched+\|^bootstrap-exits+' $I; then
  echo
  echo "**Round 3: observation matching with its reward matched or with bootstrapped exits** (warm50: 50 BC epochs at"
  echo "1e-4 first):"
  echo
  $pairs $R $I '^(obs-rewards\+|obs-matched\+|bootstrap-exits\+)'
fi
if grep -q '^long150-' $I; then
  echo
  echo "**Longer training** (150 iterations) of the intersection's best two:"
  echo
  $pairs $R $I '^long150-'
fi
if grep -q '^stop-lines+' $I; then
  echo
  echo "**With the policy stop lines** (\`--policy-stop-lines\` in training and evaluation; CFM's Krauss and the expert"
  echo "keep to stop lines anyway, so their rows above stand):"
  echo
  $pairs $R $I '^stop-lines\+'
fi
echo
echo "**ImIn-GAIL** (paper: its settings; stopgrad: --stop-discrimination-gradient; indnet-e1: one InDNet epoch;"
echo "symmetric: --symmetric-generated; dlr1e-5: the discriminator module at 1e-5, the interpolator at 1e-4):"
echo
$pairs $R $I '^imin-'
echo
echo "(Runs with an empty cell were not made; the LA and Hangzhou tables list every setting run there.)"
for d in la hz; do
  [ -f $d-results.csv ] || continue
  echo
  echo "**${d^^}** (realisation 1 under the 2019 rules, the signals cameras):"
  echo
  ../../../tools/study-table $d-results.csv
done
echo
echo "**The learning curves' best iterations** (\`best-iteration.sh curves-*.dat\`: every 5 iterations, mean over"
echo "seeds 1-3 on the tuning realisation; the curves with the stop lines on the networks with signals):"
echo
echo "| curves | setting | best iteration | its mean RMSE_pos km | at the last iteration |"
echo "|---|---|---:|---:|---:|"
./best-iteration.sh curves-*.dat | sed 's/^/| /; s/$/ |/'
echo
echo "**What the policy class can do with full supervision** (\`dense-bc.sh\`: BC on the tuning realisation's dense"
echo "points, 50 epochs, with the stop lines; not a method of the tables):"
echo
echo "| dataset | BC rate | RMSE_pos km by seed 1, 2, 3 | mean |"
echo "|---|---|---|---:|"
awk -F, 'NR > 1 { k = $1 " | " $2; if (!(k in n)) order[++m] = k; v[k] = v[k] (n[k]++ ? ", " : "") sprintf("%.3f", $4); s[k] += $4 }
  END { for (i = 1; i <= m; i++) { k = order[i]; printf "| %s | %s | %.3f |\n", k, v[k], s[k] / n[k] } }' dense-bc-results.csv
