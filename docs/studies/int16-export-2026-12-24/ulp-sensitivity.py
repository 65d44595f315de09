#!/usr/bin/python3
"""How much a policy's RMSE_pos moves when its float32 weights move by one unit in the last place: each of
`count` copies of the model has every weight and bias moved one ulp up or down (a fixed pseudo-random sign per
number and copy), and is evaluated with the run's own eval_command. The spread is the evaluation's sensitivity to
perturbations far smaller than int16's (a float32 ulp of a weight near 0.3 is 3e-8; int16 rounds at about 1e-5).
Usage: ulp-sensitivity.py <imin> <results folder> <work dir> <run name> [count]"""
import importlib.util, json, os, random, struct, sys, zlib

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("int16_eval_lib", os.path.join(here, "int16-eval.py"))
imin, results, work, name = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3]), sys.argv[4]
count = int(sys.argv[5]) if len(sys.argv) > 5 else 5
sys.argv = [sys.argv[0], imin, results, work, "--no-table--"]
lib = importlib.util.module_from_spec(spec)
spec.loader.exec_module(lib)

folder = os.path.join(results, "runs", name)
result = json.load(open(os.path.join(folder, "result.json")))
data = bytearray(open(os.path.join(folder, "model.imn"), "rb").read())
assert data[6] == 0, "a float32 model"
layers = data[7]
offset = 12 + 12 * layers
numbers = []  # offsets of every float weight and bias
for k in range(layers):
    inputs, outputs = struct.unpack_from("<II", data, 12 + 12 * k)
    numbers += range(offset, offset + 4 * inputs * outputs, 4)
    offset += 4 * inputs * outputs
    numbers += range(offset, offset + 4 * outputs, 4)
    offset += 4 * outputs
base = lib.evaluate(result, os.path.join(folder, "model.imn"))
print(f"{name}: float32 RMSE_pos {base:.6f} km")
for copy in range(count):
    rng = random.Random(copy + 1)
    moved = bytearray(data)
    for at in numbers:
        bits = struct.unpack_from("<I", moved, at)[0]
        if bits & 0x7FFFFFFF == 0:
            continue
        struct.pack_into("<I", moved, at, bits + (1 if rng.random() < 0.5 else -1))
    struct.pack_into("<I", moved, len(moved) - 4, zlib.crc32(bytes(moved[:-4])) & 0xFFFFFFFF)
    path = os.path.join(work, f"{name}-ulp{copy + 1}.imn")
    open(path, "wb").write(moved)
    rmse = lib.evaluate(result, path)
    print(f"  copy {copy + 1}: RMSE_pos {rmse:.6f} km, ratio {rmse / base:.4f}", flush=True)
