#!/usr/bin/python3
"""The PyTorch peer of imin's TRPO update (DESIGN.md section 8), written for this comparison in the manner of
Khrylx/PyTorch-RL's trpo_step: a 11-32-32-2 tanh policy with a Beta head (alpha, beta = 1 + softplus), a 11-32-32-1
value net, 5,000 samples, one thread. The Fisher-vector product is PyTorch-RL's default form (use_fim: J^T M J v
with J v by the double-backward trick and M the Beta's Fisher matrix in trigamma form) or its direct form (the
Hessian of the mean KL by double backprop); conjugate gradient 10 iterations with damping 0.1, a backtracking line
search of 10 halvings; the value fit is either imin's (Adam 1e-3, 5 epochs, minibatch 64) or PyTorch-RL's own (L-BFGS, 25
iterations). Prints one line per repetition: seconds of the update, float64 or float32.

usage: peer_trpo.py --dtype float64|float32 --value-fit adam|lbfgs --fvp fim|direct --repetitions N
"""
import argparse
import math
import time

import torch


def mlp(widths, dtype):
    layers = []
    for i in range(len(widths) - 1):
        layers.append(torch.nn.Linear(widths[i], widths[i + 1]))
        if i + 2 < len(widths):
            layers.append(torch.nn.Tanh())
    return torch.nn.Sequential(*layers).to(dtype)


def beta_of(policy, states):
    z = policy(states)
    return torch.distributions.Beta(1 + torch.nn.functional.softplus(z[:, 0]),
                                    1 + torch.nn.functional.softplus(z[:, 1]))


def flat(params):
    return torch.cat([p.reshape(-1) for p in params])


def set_flat(model, vector):
    at = 0
    for p in model.parameters():
        n = p.numel()
        p.data.copy_(vector[at:at + n].view_as(p))
        at += n


def concentrations(policy, states):
    z = policy(states)
    return torch.stack([1 + torch.nn.functional.softplus(z[:, 0]), 1 + torch.nn.functional.softplus(z[:, 1])], 1)


def update(policy, value, states, actions, returns, advantages, value_fit, fvp_form):
    with torch.no_grad():
        old = beta_of(policy, states)
        fixed_log_probs = old.log_prob(actions)
        old_alpha, old_beta = old.concentration1.clone(), old.concentration0.clone()

    def surrogate():
        return (advantages * torch.exp(beta_of(policy, states).log_prob(actions) - fixed_log_probs)).mean()

    def mean_kl():
        old_d = torch.distributions.Beta(old_alpha, old_beta)
        return torch.distributions.kl_divergence(old_d, beta_of(policy, states)).mean()

    def fvp_direct(v):
        grads = torch.autograd.grad(mean_kl(), policy.parameters(), create_graph=True)
        g_v = (flat(grads) * v).sum()
        return flat(torch.autograd.grad(g_v, policy.parameters())).detach() + 0.1 * v

    def fvp_fim(v):
        mu = concentrations(policy, states)  # n x 2: alpha, beta
        a, b = mu[:, 0].detach(), mu[:, 1].detach()
        both = torch.polygamma(1, a + b)
        m_aa, m_ab, m_bb = torch.polygamma(1, a) - both, -both, torch.polygamma(1, b) - both
        t = torch.ones_like(mu, requires_grad=True)
        jt = flat(torch.autograd.grad((mu * t).sum(), policy.parameters(), create_graph=True))
        jv = torch.autograd.grad((jt * v).sum(), t)[0]
        mjv = torch.stack([m_aa * jv[:, 0] + m_ab * jv[:, 1], m_ab * jv[:, 0] + m_bb * jv[:, 1]], 1)
        jtmjv = flat(torch.autograd.grad((mjv * mu).sum(), policy.parameters())).detach()
        return jtmjv / states.shape[0] + 0.1 * v

    fvp = fvp_fim if fvp_form == "fim" else fvp_direct

    g = flat(torch.autograd.grad(surrogate(), policy.parameters())).detach()
    x = torch.zeros_like(g)
    r, p = g.clone(), g.clone()
    rr = r.dot(r)
    for _ in range(10):
        ap = fvp(p)
        alpha = rr / p.dot(ap)
        x += alpha * p
        r -= alpha * ap
        new_rr = r.dot(r)
        p = r + new_rr / rr * p
        rr = new_rr
    shs = 0.5 * x.dot(fvp(x))
    full = x * math.sqrt(0.01 / shs.item())
    before = flat(policy.parameters()).detach().clone()
    with torch.no_grad():
        s0 = surrogate().item()
    accepted = False
    for k in range(11):
        set_flat(policy, before + 0.5 ** k * full)
        with torch.no_grad():
            if surrogate().item() - s0 > 0 and mean_kl().item() <= 0.01:
                accepted = True
                break
    if not accepted:
        set_flat(policy, before)

    if value_fit == "adam":
        optimiser = torch.optim.Adam(value.parameters(), lr=1e-3)
        n = states.shape[0]
        for _ in range(5):
            order = torch.randperm(n)
            for start in range(0, n, 64):
                idx = order[start:start + 64]
                optimiser.zero_grad()
                loss = (value(states[idx]).squeeze(1) - returns[idx]).pow(2).mean()
                loss.backward()
                optimiser.step()
    else:
        optimiser = torch.optim.LBFGS(value.parameters(), max_iter=25)

        def closure():
            optimiser.zero_grad()
            loss = (value(states).squeeze(1) - returns).pow(2).mean()
            loss.backward()
            return loss
        optimiser.step(closure)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--dtype", default="float64", choices=["float64", "float32"])
    parser.add_argument("--value-fit", default="adam", choices=["adam", "lbfgs"])
    parser.add_argument("--fvp", default="fim", choices=["fim", "direct"])
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(1)
    dtype = torch.float64 if args.dtype == "float64" else torch.float32
    policy, value = mlp([11, 32, 32, 2], dtype), mlp([11, 32, 32, 1], dtype)
    states = torch.rand(5000, 11, dtype=dtype)
    with torch.no_grad():
        actions = beta_of(policy, states).sample().clamp(1e-6, 1 - 1e-6)
    advantages = 1.0 - actions
    advantages = (advantages - advantages.mean()) / advantages.std()
    returns = advantages.clone()
    initial_policy = flat(policy.parameters()).detach().clone()
    initial_value = flat(value.parameters()).detach().clone()
    for _ in range(args.repetitions):
        set_flat(policy, initial_policy)
        set_flat(value, initial_value)
        start = time.perf_counter()
        update(policy, value, states, actions, returns, advantages, args.value_fit, args.fvp)
        print(f"{time.perf_counter() - start:.6f}")


if __name__ == "__main__":
    main()
