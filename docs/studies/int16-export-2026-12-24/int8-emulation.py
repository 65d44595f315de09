#!/usr/bin/python3
"""Would an int8 form (TFLite Micro's convention: int8 weights with one scale per output channel, int8 activations
with one scale per tensor chosen from calibration points, int32 accumulators, requantisation by a real multiplier,
tanh/sigmoid through 256-entry tables over each input's calibrated int8 scale, as TFLite's LUTs, the Beta head's softplus in float) keep a
trained model's decisions within 0.01 of its range? An emulation in numpy, not a kernel: every rounding of the int8
path is modelled, the arithmetic around it is double precision. Usage: int8-emulation.py <folder with runs/>"""
import glob, os, struct, sys
import numpy as np

rng = np.random.default_rng(1)


def read_imn(path):
    b = open(path, "rb").read()
    assert b[:4] == b"IMN1" and b[6] == 0, path
    n, layers, at = b[7], [], 12 + 12 * b[7]
    for k in range(n):
        i, o = struct.unpack_from("<II", b, 12 + 12 * k)
        act = b[12 + 12 * k + 8]
        w = np.frombuffer(b, "<f4", i * o, at).reshape(o, i).astype(np.float64)
        at += 4 * i * o
        bias = np.frombuffer(b, "<f4", o, at).astype(np.float64)
        at += 4 * o
        layers.append((w, bias, act))
    return layers


def act(kind, z):
    return [lambda z: z, lambda z: np.maximum(z, 0), np.tanh, lambda z: 1 / (1 + np.exp(-z)),
            lambda z: np.logaddexp(0, z)][kind](z)


def forward_float(layers, x):
    pre = []
    for w, b, a in layers:
        z = x @ w.T + b
        pre.append(z)
        x = act(a, z)
    return x, pre


def q8(v, scale):
    return np.clip(np.round(v / scale), -128, 127)


def forward_int8(layers, x, calibration):
    # Per-tensor activation scales from the calibration points (symmetric, max |value| / 127).
    _, pre = forward_float(layers, calibration)
    s_in = np.abs(calibration).max() / 127
    xq = q8(x, s_in) * s_in
    for k, (w, b, a) in enumerate(layers):
        s_w = np.abs(w).max(axis=1, keepdims=True) / 127  # per output channel
        wq = q8(w, s_w) * s_w
        bq = np.round(b / (s_in * s_w[:, 0])) * (s_in * s_w[:, 0])  # int32 bias in the accumulator's scale
        z = xq @ wq.T + bq
        if a in (2, 3):  # tanh / sigmoid: int8 input at its own calibrated scale, a 256-entry table, output 1/128
            s_pre = np.abs(pre[k]).max() / 127
            zq = q8(z, s_pre) * s_pre
            y = np.clip(np.round(act(a, zq) * 128), -128, 127) / 128
            s_out = 1 / 128
        elif k + 1 < len(layers):
            s_out = np.abs(act(a, pre[k])).max() / 127
            y = q8(act(a, q8(z, np.abs(pre[k]).max() / 127) * (np.abs(pre[k]).max() / 127)), s_out) * s_out
        else:
            s_out = np.abs(pre[k]).max() / 127
            y = act(a, q8(z, s_out) * s_out)
        xq, s_in = y, s_out
    return xq


def box_points(n_in, count):
    if n_in == 11:  # the policy's feature box (learner/export/quantization_check.cpp)
        lo = np.array([0.1] + [0] * 10)
        hi = np.array([1.0, 1.5, 1, 1.5, 1, 1, 1, 1, 1, 1.5, 1])
        return np.vstack([lo, hi, lo + rng.random((count, 11)) * (hi - lo)])
    x = rng.uniform(-1, 1, (count, n_in))  # the interpolator's box: anchors in [-1, 1], the time in [0, 1]
    x[:, 24] = rng.random(count)
    return x


def beta_mean(z):
    a, b = 1 + np.logaddexp(0, z[:, 0]), 1 + np.logaddexp(0, z[:, 1])
    return a / (a + b)


rows = []
for path in sorted(glob.glob(os.path.join(sys.argv[1], "runs", "*", "*.imn"))):
    layers = read_imn(path)
    n_in = layers[0][0].shape[1]
    calibration, check = box_points(n_in, 2000), box_points(n_in, 2000)
    f, _ = forward_float(layers, check)
    q = forward_int8(layers, check, calibration)
    policy = n_in == 11
    error = np.abs(beta_mean(q) - beta_mean(f)) if policy else np.abs(q - f).max(axis=1) / 2
    rows.append((error.max(), error.mean(), policy, os.path.relpath(path, sys.argv[1])))
for policy in (True, False):
    chosen = [r for r in rows if r[2] == policy]
    worst = np.array([r[0] for r in chosen])
    print(f"{'policies' if policy else 'interpolators'}: {len(chosen)}; worst error over the box: median "
          f"{np.median(worst):.3g}, max {worst.max():.3g}; within 0.01: {int((worst <= 0.01).sum())}")
    for r in sorted(chosen)[-3:]:
        print(f"  {r[3]}: worst {r[0]:.3g}, mean {r[1]:.3g}")
