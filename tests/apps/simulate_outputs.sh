#!/usr/bin/env bash
# `imin simulate --outputs`: each subset writes exactly its files, each identical to the full run's (the state hash
# too), and so does --single-thread (no writer thread); an unknown output is refused in one line. Streamed outputs
# appear only at the end: a run stopped by SIGINT exits 130 and leaves no file and no temporary; one killed by
# SIGKILL leaves only temporaries, which the next successful run into the folder removes.
# Usage: simulate_outputs.sh IMIN WORK_DIR
set -euo pipefail
imin=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "simulate_outputs: $*" >&2; exit 1; }
run=(simulate --scenario hangzhou_4x4 --duration 300 --cameras rate:0.1)
"$imin" "${run[@]}" --out "$work/all" > /dev/null
hash_of() { grep -o '"state_hash": *"[0-9a-f]*"' "$1/summary.json" | grep -o '[0-9a-f]\{16\}'; }
for subset in summary dense sparse,log dense,summary log,sparse,summary; do
  folder="$work/only_${subset//,/_}"
  "$imin" "${run[@]}" --outputs "$subset" --out "$folder" > /dev/null
  expected=()
  for name in dense sparse summary log; do
    case ",$subset," in *",$name,"*) ;; *) continue ;; esac
    case $name in dense) file=dense.csv ;; sparse) file=sparse.csv ;; summary) file=summary.json ;; log) file=run.log ;; esac
    expected+=("$file")
    if [[ $name == summary ]]; then
      [[ $(hash_of "$folder") == $(hash_of "$work/all") ]] || fail "--outputs $subset: another state hash"
    else
      cmp -s "$folder/$file" "$work/all/$file" || fail "--outputs $subset: $file differs from the full run's"
    fi
  done
  actual=$(cd "$folder" && ls | sort | tr '\n' ' ')
  wanted=$(printf '%s\n' "${expected[@]}" | sort | tr '\n' ' ')
  [[ $actual == "$wanted" ]] || fail "--outputs $subset wrote [$actual], expected [$wanted]"
done
# The writer thread and the stepping thread write the same bytes.
"$imin" "${run[@]}" --single-thread --out "$work/single" > /dev/null
for file in dense.csv sparse.csv run.log; do
  cmp -s "$work/single/$file" "$work/all/$file" || fail "--single-thread wrote another $file"
done
grep -q '"writer_thread": false' "$work/single/summary.json" || fail "--single-thread: summary.json says otherwise"
if message=$("$imin" "${run[@]}" --outputs dense,counts --out "$work/bad" 2>&1); then fail "--outputs counts accepted"; fi
[[ $message == "imin: error: --outputs: \`counts\` is not an output; expected a list of dense, sparse, summary, log" ]] ||
  fail "--outputs counts: $message"
[[ ! -e $work/bad ]] || fail "a refused --outputs created the folder"

# A long run (a day of the ring's 20,000 vehicles), stopped once it is writing.
long=(simulate --scenario ring:20000 --driver idm --duration 86400 --out "$work/stopped")
wait_for_temporaries() {
  for _ in $(seq 1 200); do
    compgen -G "$work/stopped/dense.csv.tmp.*" > /dev/null && return 0
    sleep 0.05
  done
  fail "the long run wrote no temporary in 10 s"
}
"$imin" "${long[@]}" > "$work/stopped.out" 2>&1 &
pid=$!
wait_for_temporaries
kill -INT "$pid"
status=0
wait "$pid" || status=$?
[[ $status == 130 ]] || fail "SIGINT: exit status $status, expected 130"
grep -q "interrupted by SIGINT: nothing was written" "$work/stopped.out" || fail "SIGINT: $(cat "$work/stopped.out")"
[[ -z $(ls -A "$work/stopped") ]] || fail "SIGINT left: $(ls "$work/stopped")"

"$imin" "${long[@]}" > /dev/null 2>&1 &
pid=$!
wait_for_temporaries
kill -KILL "$pid"
wait "$pid" 2> /dev/null || true
[[ -z $(cd "$work/stopped" && ls | grep -v '\.tmp\.') ]] || fail "SIGKILL left a file that is not a temporary"
"$imin" simulate --scenario ring --driver idm --duration 5 --out "$work/stopped" > /dev/null
leftover=$(cd "$work/stopped" && ls | grep '\.tmp\.' || true)
[[ -z $leftover ]] || fail "the next run left the killed run's temporaries: $leftover"
echo "ok: --outputs subsets identical to the full run; SIGINT leaves nothing, SIGKILL only temporaries, removed next run"
