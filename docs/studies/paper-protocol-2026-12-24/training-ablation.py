#!/usr/bin/python3
# Issue 28: the released training of GAIL and ImIn-GAIL, one element taken out at a time, every model tested as the
# paper's protocol tests it. Each run repeats a paper run of an `imin experiment --protocol paper` folder (its own
# `train --protocol paper` command from its result.json) with one more option, trains into <out>, and evaluates it
# with that paper run's own evaluation command (the released test):
#   released          the paper run's training itself, again (the table's cell, to the last digit)
#   no-forcing        --policy-teacher-forced=false: the policy drives in training (its speed, capped by nothing)
#   no-frozen-D       --discriminator-rounds 0 --discriminator-steps 5 (ImIn-GAIL: --indnet-...): D keeps learning, 5
#                     steps of 2,048 rows in every iteration (about as many in all as the released 500 once)
#   gamma-0.99        --gamma 0.99: discounted returns, as DESIGN.md's TRPO
#   no-schedule       --update-window 0: one update per whole episode (30 updates)
# Prints one CSV row per (dataset, method, variant, seed), RMSE_pos of the released test (km), then the means as
# Markdown.
#   usage: training-ablation.py <experiment folder> <imin binary> <out folder> [datasets, default ring,la_1x4]
#          [jobs, default 2]
import concurrent.futures, json, os, statistics, subprocess, sys

folder, imin, out = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
datasets = (sys.argv[4] if len(sys.argv) > 4 else "ring,la_1x4").split(",")
jobs = int(sys.argv[5]) if len(sys.argv) > 5 else 2
methods = ["gail", "imin-gail"]
variants = {
    "released": {"gail": [], "imin-gail": []},
    "no-forcing": {"gail": ["--policy-teacher-forced=false"], "imin-gail": ["--policy-teacher-forced=false"]},
    "no-frozen-D": {"gail": ["--discriminator-rounds", "0", "--discriminator-steps", "5"],
                    "imin-gail": ["--indnet-rounds", "0", "--indnet-steps", "5"]},
    "gamma-0.99": {"gail": ["--gamma", "0.99"], "imin-gail": ["--gamma", "0.99"]},
    "no-schedule": {"gail": ["--update-window", "0"], "imin-gail": ["--update-window", "0"]},
}


def measure(item):
    d, m, v, seed = item
    run = json.load(open(f"{folder}/runs/paper-{d}-{m}-seed{seed}/result.json"))
    model = f"{out}/{d}-{m}-{v}-seed{seed}.imn"
    train = list(run["train_command"])
    train[train.index("--out") + 1] = model
    k = train.index("--out")
    train = train[:k] + variants[v][m] + train[k:]
    done = subprocess.run([imin] + train, capture_output=True, text=True, cwd=folder)
    if done.returncode != 0:
        raise SystemExit(f"{d} {m} {v} {seed}: {done.stderr.strip()}")
    evaluate = list(run["eval_command"])
    evaluate[evaluate.index("--model") + 1] = model
    done = subprocess.run([imin] + evaluate, capture_output=True, text=True, cwd=folder)
    if done.returncode != 0:
        raise SystemExit(f"{d} {m} {v} {seed}: {done.stderr.strip()}")
    return item, json.loads(done.stdout)["rmse_pos_km"]


os.makedirs(out, exist_ok=True)
items = [(d, m, v, seed) for d in datasets for m in methods for v in variants for seed in range(1, 6)]
with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
    results = list(pool.map(measure, items))
print("dataset,method,variant,seed,rmse_pos_km")
for (d, m, v, seed), pos in results:
    print(f"{d},{m},{v},{seed},{pos:.17g}")
print()
print("| dataset | method | " + " | ".join(variants) + " |")
print("|---|---|" + "---:|" * len(variants))
for d in datasets:
    for m in methods:
        cells = []
        for v in variants:
            values = [pos for (dd, mm, vv, _), pos in results if (dd, mm, vv) == (d, m, v)]
            cells.append(f"{statistics.mean(values):.3f} ± {statistics.stdev(values):.3f}")
        print(f"| {d} | {m} | " + " | ".join(cells) + " |")
