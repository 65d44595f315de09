#!/usr/bin/python3
"""Each trained policy of a results folder, evaluated as float32 and as its int16 export, with its run's own
evaluation command (result.json's eval_command); and each interpolator's export check. Prints a markdown table.
Usage: int16-eval.py <imin> <results folder> <work dir> [run name ...]   (default: the runs whose model.imn exists)
The experts: experts/ring is simulated again from its expert.json's simulated_by (as the committed-models test
does); LA's is the paper's dense.csv from data/; others are taken from <results folder>/experts."""
import json, os, re, shutil, subprocess, sys

imin, results, work = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
root = os.path.abspath(os.path.join(os.path.dirname(__file__), "../../.."))
os.makedirs(work, exist_ok=True)


def run(args):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(args)}: {p.stdout}{p.stderr}")
    return p.stdout


def expert(name):
    path = os.path.join(work, "experts", name)
    if os.path.isdir(path):
        return path
    source = os.path.join(results, "experts", name)
    if name == "la_1x4":
        os.makedirs(path)
        shutil.copy(os.path.join(root, "data/imingail_paper/la_1x4/dense.csv"), path)
    elif os.path.exists(os.path.join(source, "dense.csv")):
        shutil.copytree(source, path)
    else:
        words = json.load(open(os.path.join(source, "expert.json")))["simulated_by"].split()[1:]
        words[words.index("--out") + 1] = path
        run([imin] + words)
    return path


def evaluate(result, model):
    words, skip, command = result["eval_command"], False, [imin]
    for k, word in enumerate(words[1:] if words[0] == "imin" else words):
        if skip:
            skip = False
        elif word == "--tracks":
            skip = True
        elif word.startswith("experts/"):
            command.append(expert(word.split("/")[1]))
        elif word == "--model":
            command.append(word)
        elif word.startswith("runs/") and word.endswith(".imn"):
            command.append(model)
        else:
            command.append(word)
    return json.loads(run(command))["rmse_pos_km"]


def action_errors(text):
    m = re.search(r"worst ([0-9.e+-]+), mean ([0-9.e+-]+)", text)
    return float(m.group(1)), float(m.group(2))


if sys.argv[4:] == ["--no-table--"]:  # imported by ulp-sensitivity.py for its helpers
    names = []
else:
    names = sys.argv[4:] or sorted(d for d in os.listdir(os.path.join(results, "runs"))
                               if os.path.exists(os.path.join(results, "runs", d, "model.imn")))
if names:
    print("| run | model | worst / mean error (of the range) | RMSE_pos float32 (km) | int16 (km) | int16 / float32 |")
    print("|---|---|---|---:|---:|---:|")
for name in names:
    folder = os.path.join(results, "runs", name)
    result = json.load(open(os.path.join(folder, "result.json")))
    for file in ("model.imn", "model.interpolator.imn"):
        source = os.path.join(folder, file)
        if not os.path.exists(source):
            continue
        fixed = os.path.join(work, f"{name}-{file}")
        worst, mean = action_errors(run([imin, "export", "--model", source, "--quantize", "int16", "--format", "imn",
                                         "--out", fixed]))
        if file == "model.imn":
            f, q = evaluate(result, source), evaluate(result, fixed)
            print(f"| `{name}` | policy | {worst:.2e} / {mean:.2e} | {f:.6f} | {q:.6f} | {q / f:.4f} |", flush=True)
        else:
            print(f"| `{name}` | interpolator | {worst:.2e} / {mean:.2e} | | | |", flush=True)
