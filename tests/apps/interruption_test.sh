#!/usr/bin/env bash
# Interrupted training and experiments lose nothing: `imin train` (GAIL, ImIn-GAIL, BC, CFM-RS) and
# `imin experiment` are stopped at pseudo-random points by SIGINT, SIGTERM and SIGKILL, and rerunning the same
# command each time ends with models bit-identical to an uninterrupted run's (and, for the experiment, the same
# tables). Each stop must say what it kept (SIGINT/SIGTERM), exit with 128 + the signal, leave no half-written file
# and no child process behind.
# Usage: interruption_test.sh IMIN WORK_DIR [small]   (IMIN_KILL_SEED picks other stop points; the default is fixed)
#   small: budgets about a third as large and GAIL stopped 3 times, not 6, for the sanitizer build, still with every
#   kind of stop of every command landing during a run
set -euo pipefail
imin=$1
work=$2
small=${3:-}
budget() { if [[ -n $small ]]; then echo "$2"; else echo "$1"; fi; }  # budget FULL SMALL
rm -rf "$work"
mkdir -p "$work"
cd "$work"

seed=${IMIN_KILL_SEED:-20261218}
echo "stop points from IMIN_KILL_SEED=$seed"
random_below() {  # a number in [0, $1) from a fixed linear congruential sequence
  seed=$(((seed * 1103515245 + 12345) % 2147483648))
  echo $((seed / 65536 % $1))
}
fail() { echo "FAIL: $*" >&2; exit 1; }
interrupted=0 killed=0

# Counts the lines of `file` that start with `prefix` (0 when the file is not there yet).
progress() { grep -c "^$2" "$1" 2>/dev/null || true; }

# Starts `command...` in the background, waits until `log` shows one more `unit` line than before (so each stop
# lands later than the last one), waits a pseudo-random 0-299 ms more, sends `signal`, and checks how it ended.
stop_once() {
  local signal=$1 log=$2 unit=$3
  shift 3
  local before
  before=$(progress "$log" "$unit")
  "$@" > stop.stdout 2> stop.stderr &
  local pid=$!
  while kill -0 "$pid" 2> /dev/null && [[ $(progress "$log" "$unit") -le $before ]]; do sleep 0.02; done
  sleep "0.$(printf '%03d' "$(random_below 300)")"
  local children
  children=$(pgrep -P "$pid" || true)
  kill -s "$signal" "$pid" 2> /dev/null || true
  local rc=0
  wait "$pid" || rc=$?
  if [[ $rc -eq 0 ]]; then
    echo "  $signal came after the run had finished"
    return
  fi
  local expected=$((128 + $(kill -l "$signal")))
  [[ $rc -eq $expected ]] || { cat stop.stderr >&2; fail "$* stopped by $signal exited with $rc, expected $expected"; }
  if [[ $signal != KILL ]]; then
    grep -q "^imin: interrupted by SIG$signal: .*rerun the same command to continue" stop.stderr ||
      { cat stop.stderr >&2; fail "no 'interrupted by SIG$signal ... rerun' line"; }
    interrupted=$((interrupted + 1))
  else
    killed=$((killed + 1))
  fi
  # Children (of an experiment) end with it: passed the stop, or killed with it.
  for child in $children; do
    for _ in $(seq 100); do kill -0 "$child" 2> /dev/null || break; sleep 0.05; done
    ! kill -0 "$child" 2> /dev/null || fail "child $child of $pid outlived a $signal"
  done
  echo "  $signal after $(progress "$log" "$unit") log lines '$unit': $(tail -n 1 stop.stderr | cut -c1-100)"
}

# Trains with `args...` once uninterrupted into ref/, then into cut/ with a stop per signal in `signals`, rerunning
# the same command each time, and compares the models written.
check_train() {
  local name=$1 unit=$2 signals=$3
  shift 3
  echo "train $name: stops by $signals"
  local started=$SECONDS
  mkdir -p "ref-$name" "cut-$name"
  "$imin" train "$@" --out "ref-$name/model" > /dev/null 2> "ref-$name/stderr" || { cat "ref-$name/stderr"; fail "reference run"; }
  for signal in $signals; do
    stop_once "$signal" "cut-$name/model.train.log" "$unit" "$imin" train "$@" --out "cut-$name/model"
  done
  "$imin" train "$@" --out "cut-$name/model" > /dev/null 2> "cut-$name/stderr" || { cat "cut-$name/stderr"; fail "last rerun"; }
  grep -q "continuing from cut-$name/model.ckpt" "cut-$name/stderr" || fail "the last rerun did not continue"
  for f in ref-"$name"/model*; do
    [[ $f == *.train.log || $f == */stderr ]] && continue
    cmp "$f" "cut-$name/${f#ref-$name/}" || fail "$name: ${f#ref-$name/} differs from the uninterrupted run's"
  done
  leftovers=$(find "cut-$name" -name '*.tmp*' -o -name '*.part')
  [[ -z $leftovers ]] || fail "half-written files left: $leftovers"
  echo "  identical to the uninterrupted run ($((SECONDS - started)) s)"
}

"$imin" simulate --scenario ring --duration 120 --seed 1 --out ring > /dev/null
expert=(--scenario ring --scenario-seed 1 --expert ring)
check_train gail "iteration [0-9]" "$(budget "INT TERM KILL INT KILL TERM" "INT TERM KILL")" --method gail \
  "${expert[@]}" --iterations "$(budget 24 8)"
check_train imin-gail "iteration [0-9]" "TERM KILL" --method imin-gail "${expert[@]}" --iterations "$(budget 8 5)" \
  --indnet-epochs 2
check_train bc "epoch [0-9]" "INT KILL" --method bc "${expert[@]}" --iterations "$(budget 1500 500)"
check_train cfm-rs "evaluation [0-9]" "TERM KILL" --method cfm-rs "${expert[@]}" --iterations "$(budget 1500 500)"

echo "experiment: stops by TERM KILL INT"
started=$SECONDS
grid=(experiment --quick --scenarios ring --methods gail,bc,cfm-rs --two-step-scenarios none --sparsity-scenarios none
      --iterations "$(budget 24 6)" --bc-epochs 60 --cfm-draws 30 --jobs 2)
"$imin" "${grid[@]}" --out ex-ref > ex-ref.stdout 2> ex-ref.stderr || { cat ex-ref.stderr; fail "reference experiment"; }
for signal in TERM KILL INT; do
  # Progress of an experiment: iterations of its GAIL run (the longest, started first).
  stop_once "$signal" ex-cut/runs/table2-ring-gail-seed1/model.imn.train.log "iteration [0-9]" "$imin" "${grid[@]}" --out ex-cut
done
"$imin" "${grid[@]}" --out ex-cut > ex-cut.stdout 2> ex-cut.stderr || { cat ex-cut.stderr; fail "last experiment rerun"; }
for run in ex-ref/runs/*; do
  key=${run#ex-ref/runs/}
  for f in "$run"/model.imn "$run"/model.json; do
    [[ -e $f ]] && { cmp "$f" "ex-cut/runs/$key/${f##*/}" || fail "experiment: $key/${f##*/} differs"; }
  done
  cmp "$run/eval.json" "ex-cut/runs/$key/eval.json" || fail "experiment: $key/eval.json differs"
done
# The tables, but for the seconds each run took.
for t in table1.json table2.json; do
  diff <(grep -v seconds "ex-ref/$t") <(grep -v seconds "ex-cut/$t") || fail "experiment: $t differs"
done
leftovers=$(find ex-cut -name '*.tmp*' -o -name '*.part')
[[ -z $leftovers ]] || fail "half-written files left: $leftovers"
echo "  identical to the uninterrupted experiment ($((SECONDS - started)) s)"

echo "stops: $interrupted by SIGINT/SIGTERM (checkpoint written, clean exit), $killed by SIGKILL"
[[ $interrupted -ge 3 && $killed -ge 2 ]] || fail "too few stops landed during a run ($interrupted + $killed)"
echo "interruption test passed"
