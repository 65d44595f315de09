#!/usr/bin/python3
"""The PyTorch peer of imin's GAIL discriminator work (DESIGN.md section 8; imin_learner_bench BM_GailDiscriminator),
written for this comparison in the manner of the paper's GAIL code: D(s, a) a 12-32-32-1 tanh MLP with a sigmoid,
binary cross-entropy with D = P(expert), Adam 1e-3, 10 epochs over 5,000 generated samples in minibatches of 32,
each minibatch balanced with 32 expert samples drawn in a reshuffled cycle over 1,500 expert samples, then the loss
and accuracy of both classes over all samples; one thread. Prints one line per repetition: seconds of that work.

usage: peer_discriminator.py --dtype float64|float32 --repetitions N
"""
import argparse
import time

import torch

from peer_trpo import mlp  # the same tanh MLP as the TRPO peer's networks


def train(discriminator, expert, generated, epochs, minibatch):
    optimiser = torch.optim.Adam(discriminator.parameters(), lr=1e-3)
    bce = torch.nn.BCEWithLogitsLoss()
    n_g, n_e = generated.shape[0], expert.shape[0]
    e_order, e_at = torch.randperm(n_e), 0
    labels = torch.cat([torch.zeros(minibatch, 1, dtype=generated.dtype), torch.ones(minibatch, 1, dtype=generated.dtype)])
    for _ in range(epochs):
        g_order = torch.randperm(n_g)
        for start in range(0, n_g, minibatch):
            g = g_order[start:start + minibatch]
            m = g.shape[0]
            if e_at + m > n_e:  # the expert cycle starts again, in a new order
                e_order, e_at = torch.randperm(n_e), 0
            e = e_order[e_at:e_at + m]
            e_at += m
            inputs = torch.cat([generated[g], expert[e]])
            target = labels if m == minibatch else torch.cat([labels[:m], labels[minibatch:minibatch + m]])
            optimiser.zero_grad()
            loss = bce(discriminator(inputs), target)
            loss.backward()
            optimiser.step()
    with torch.no_grad():
        d_e = discriminator(expert)
        d_g = discriminator(generated)
        loss = 0.5 * (bce(d_e, torch.ones_like(d_e)) + bce(d_g, torch.zeros_like(d_g)))
        accuracy = ((d_e > 0).double().mean().item(), (d_g < 0).double().mean().item())
    return loss.item(), accuracy


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--dtype", default="float64", choices=["float64", "float32"])
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(1)
    dtype = torch.float64 if args.dtype == "float64" else torch.float32
    generated = torch.rand(5000, 12, dtype=dtype)
    expert = generated[:1500] * 0.9
    discriminator = mlp([12, 32, 32, 1], dtype)
    initial = [p.detach().clone() for p in discriminator.parameters()]
    for _ in range(args.repetitions):
        with torch.no_grad():
            for p, q in zip(discriminator.parameters(), initial):
                p.copy_(q)
        start = time.perf_counter()
        train(discriminator, expert, generated, 10, 32)
        print(f"{time.perf_counter() - start:.6f}")


if __name__ == "__main__":
    main()
