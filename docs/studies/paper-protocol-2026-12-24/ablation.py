#!/usr/bin/python3
# Issue 28: from the strict protocol to the paper's, one element at a time, on the models of an `imin experiment`
# folder that ran both protocols (`--protocol both`, or strict then paper in the same folder). Each step re-runs
# `imin eval` of a run's own evaluation command with one more element of the released protocol:
#   strict      the run's own evaluation (Table 2): the Beta mean, DESIGN.md's metrics
#   metric      ... with the released metrics only (no cap), over the dataset's released episode
#   cap         strict + the test cap (--cityflow-cap), DESIGN.md's metrics
#   cap+sample  + the Beta draw of seed 500 (policies only; the same as cap for CFM)
#   cap+sample+metric   + the released metrics: the paper's test of the strict-trained model
#   paper-test  the same without the strict protocol's stop-line rule (the paper's eval exactly, as Table 2 under the
#               paper's protocol runs it)
#   paper-train the paper-trained model (GAIL, ImIn-GAIL: teacher forced, gamma 0, frozen D, 30 episodes) under the
#               strict evaluation: what the released training alone changes
#   paper       the paper-trained model under the paper's test: the cell of table2-paper
#   paper-mean  the same with the Beta mean instead of the draw (--action mean, the option the issue asks for)
# BC and CFM train the same in both protocols, so their paper-train and paper steps repeat strict and paper-test.
# Prints one CSV row per (dataset, method, step, seed) with RMSE_pos (km; the released one where the step uses the
# released metrics) and RMSE_time (s), then the mean ± sd per step as Markdown.
#   usage: ablation.py <experiment folder> <imin binary> [datasets, default ring,la_1x4] [jobs, default 2]
# The committed ablation-results.csv and ablation.md: `ablation.py <folder> <imin> ring,intersection,la_1x4,hangzhou_4x4`
# on the folder of results/ (the full run with --protocol paper after it), printed CSV then Markdown.
import concurrent.futures, json, statistics, subprocess, sys

folder, imin = sys.argv[1], sys.argv[2]
datasets = (sys.argv[3] if len(sys.argv) > 3 else "ring,la_1x4").split(",")
jobs = int(sys.argv[4]) if len(sys.argv) > 4 else 2
episode = {"ring": "500", "intersection": "500", "la_1x4": "300", "hangzhou_4x4": "500"}
methods = ["cfm-rs", "cfm-ts", "bc", "gail", "imin-gail"]
steps = ["strict", "metric", "cap", "cap+sample", "cap+sample+metric", "paper-test", "paper-train", "paper",
         "paper-mean"]


def own_command(key):
    command = list(json.load(open(f"{folder}/runs/{key}/result.json"))["eval_command"])
    if "--tracks" in command:
        k = command.index("--tracks")
        del command[k:k + 2]
    return command


def command_of(d, m, step, seed):
    strict = own_command(f"table2-{d}-{m}-seed{seed}")
    paper = own_command(f"paper-{d}-{m}-seed{seed}")
    released = ["--metrics", "released", "--episode", episode[d]]
    if step == "strict":
        return strict
    if step == "metric":
        return strict + released
    if step == "cap":
        return strict + ["--cityflow-cap"]
    if step == "cap+sample":
        return strict + ["--cityflow-cap", "--action", "sample"]
    if step == "cap+sample+metric":
        return strict + ["--cityflow-cap", "--action", "sample"] + released
    if step == "paper-test":  # the strict-trained model under the paper run's own evaluation command
        k = paper.index("--model")
        return paper[:k + 1] + [strict[strict.index("--model") + 1]] + paper[k + 2:]
    if step == "paper-train":  # the paper-trained model under the strict run's own evaluation command
        k = strict.index("--model")
        return strict[:k + 1] + [paper[paper.index("--model") + 1]] + strict[k + 2:]
    if step == "paper-mean":
        return paper + ["--action", "mean"]
    return paper


def measure(item):
    d, m, step, seed = item
    out = subprocess.run([imin] + command_of(d, m, step, seed), capture_output=True, text=True, cwd=folder)
    if out.returncode != 0:
        raise SystemExit(f"{d} {m} {step} {seed}: {out.stderr.strip()}")
    result = json.loads(out.stdout)
    return item, result["rmse_pos_km"], result["rmse_time_s"]


items = [(d, m, s, seed) for d in datasets for m in methods for s in steps for seed in range(1, 6)]
with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
    results = list(pool.map(measure, items))
print("dataset,method,step,seed,rmse_pos,rmse_time_s")
for (d, m, s, seed), pos, time in results:
    print(f"{d},{m},{s},{seed},{pos:.17g},{time:.17g}")
print()
print("| dataset | method | " + " | ".join(steps) + " |")
print("|---|---|" + "---:|" * len(steps))
for d in datasets:
    for m in methods:
        cells = []
        for s in steps:
            v = [pos for (dd, mm, ss, _), pos, _ in results if (dd, mm, ss) == (d, m, s)]
            cells.append(f"{statistics.mean(v):.3f} ± {statistics.stdev(v):.3f}")
        print(f"| {d} | {m} | " + " | ".join(cells) + " |")
