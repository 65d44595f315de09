#!/usr/bin/env bash
# Exports every model of an experiment folder to int16 (`imin export --quantize int16`, the default limit of 0.01)
# and prints one line per model: its path and the export's verdict (worst and mean error, or the refusal).
# Usage: export-all.sh <imin> <experiment folder>
set -euo pipefail
imin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
find "$2/runs" -name '*.imn' | sort | while read -r model; do
  verdict=$("$imin" export --model "$model" --quantize int16 --format imn --out "$work/m.imn" 2>&1 |
            grep -E "error of|error:" | tr '\n' ' ' || true)
  echo "$model|$verdict"
done
