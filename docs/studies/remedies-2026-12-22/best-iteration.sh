#!/bin/bash
# The amended protocol's choice of iterations (docs/LEARNER.md, "The fair tuning protocol"): for each curve of a
# tools/learning-curves .dat file, the iteration with the lowest mean RMSE_pos over its seeds, and that mean.
#   usage: best-iteration.sh <curves .dat>...
for f in "$@"; do
  awk -v file="$(basename "$f")" '
    /^# / { if (label != "") printf "%s | %s | %d | %.3f | %.3f\n", file, label, best_k, best, last
            label = substr($0, 3); sub(/: iteration.*/, "", label); best = 1e9; next }
    NF == 5 { if ($2 < best) { best = $2; best_k = $1 } last = $2 }
    END { if (label != "") printf "%s | %s | %d | %.3f | %.3f\n", file, label, best_k, best, last }' "$f"
done
