#!/usr/bin/python3
# Issue 28, a first measurement: the Table 2 models of an `imin experiment` folder (its runs/*/model.imn, seeds 1-5
# of BC, GAIL and ImIn-GAIL on every dataset) evaluated again, exactly as the run evaluated them, but with the
# paper's released test cap (--cityflow-cap); prints the strict mean beside the capped mean ± sd (RMSE_pos km).
#   usage: cap-eval.py <experiment folder with its runs' models> <imin binary>
import json, statistics, subprocess, sys

folder, imin = sys.argv[1], sys.argv[2]
table2 = json.load(open(f"{folder}/table2.json"))
print("dataset,method,strict_mean_km,capped_mean_km,capped_sd_km,capped_seeds_km")
for d in ["ring", "intersection", "la_1x4", "hangzhou_4x4"]:
    for m in ["bc", "gail", "imin-gail"]:
        values = []
        for seed in range(1, 6):
            run = json.load(open(f"{folder}/runs/table2-{d}-{m}-seed{seed}/result.json"))
            command = list(run["eval_command"])
            if "--tracks" in command:
                k = command.index("--tracks")
                del command[k:k + 2]
            out = subprocess.run([imin] + command + ["--cityflow-cap"], capture_output=True, text=True,
                                 cwd=folder, check=True)
            values.append(json.loads(out.stdout)["rmse_pos_km"])
        strict = table2[d][m]["rmse_pos_km"]["mean"]
        print(f"{d},{m},{strict:.6f},{statistics.mean(values):.6f},{statistics.stdev(values):.6f},"
              + ";".join(f"{v:.6f}" for v in values))
