#!/usr/bin/python3
"""The peer of gcp_bench's SAC update row: the same update in PyTorch (Debian's python3-torch), for the ratio in
scripts/bench's table.

Same networks (an actor with a tanh-squashed Gaussian head, twin critics and their Polyak targets, ReLU, the hidden
sizes given), batch, Adam (lr 3e-4, temperature lr 5e-3) and order as gcp_core's Sac::update: target from the
target critics at t+1, one step for each critic, one actor step through both critics, one temperature step, the
Polyak update. Prints one line: "<median> <min> <max>" updates/s over --repeat timings of --seconds each.
"""
import argparse
import math
import statistics
import time

import torch
from torch import nn


def mlp(inp, hidden, out):
    layers, last = [], inp
    for h in hidden:
        layers += [nn.Linear(last, h), nn.ReLU()]
        last = h
    layers.append(nn.Linear(last, out))
    return nn.Sequential(*layers)


class Sac:
    def __init__(self, inp, act, hidden, gamma=0.98, tau=0.005):
        self.act, self.gamma, self.tau = act, gamma, tau
        self.actor = mlp(inp, hidden, 2 * act)
        self.critics = [mlp(inp + act, hidden, 1) for _ in range(2)]
        self.targets = [mlp(inp + act, hidden, 1) for _ in range(2)]
        for t, c in zip(self.targets, self.critics):
            t.load_state_dict(c.state_dict())
            t.requires_grad_(False)
        self.log_alpha = torch.zeros(1, requires_grad=True)
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=3e-4)
        self.critic_opt = [torch.optim.Adam(c.parameters(), lr=3e-4) for c in self.critics]
        self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=5e-3)
        self.target_entropy = -float(act)

    def sample(self, x):
        out = self.actor(x)
        mean, raw = out[:, : self.act], out[:, self.act :]
        log_std = -5.0 + 0.5 * 7.0 * (torch.tanh(raw) + 1.0)  # in [-5, 2], as SacConfig's defaults
        std = log_std.exp()
        eps = torch.randn_like(mean)
        a = torch.tanh(mean + std * eps)
        logp = (-0.5 * eps.pow(2) - log_std - 0.5 * math.log(2 * math.pi) - torch.log(1 - a.pow(2) + 1e-6)).sum(1)
        return a, logp

    def update(self, s, a, r, term, s2):
        alpha = self.log_alpha.exp().detach()
        with torch.no_grad():
            a2, logp2 = self.sample(s2)
            x2 = torch.cat([s2, a2], 1)
            q_next = torch.min(self.targets[0](x2), self.targets[1](x2)).squeeze(1) - alpha * logp2
            y = r + self.gamma * (1 - term) * q_next
        x = torch.cat([s, a], 1)
        for c, opt in zip(self.critics, self.critic_opt):
            loss = (c(x).squeeze(1) - y).pow(2).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
        for c in self.critics:
            c.requires_grad_(False)
        pa, logp = self.sample(s)
        xa = torch.cat([s, pa], 1)
        actor_loss = (alpha * logp - torch.min(self.critics[0](xa), self.critics[1](xa)).squeeze(1)).mean()
        self.actor_opt.zero_grad()
        actor_loss.backward()
        self.actor_opt.step()
        for c in self.critics:
            c.requires_grad_(True)
        alpha_loss = -(self.log_alpha * (logp.detach() + self.target_entropy)).mean()
        self.alpha_opt.zero_grad()
        alpha_loss.backward()
        self.alpha_opt.step()
        with torch.no_grad():
            for t, c in zip(self.targets, self.critics):
                for pt, pc in zip(t.parameters(), c.parameters()):
                    pt.mul_(1 - self.tau).add_(pc, alpha=self.tau)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--input", type=int, required=True)
    p.add_argument("--action", type=int, required=True)
    p.add_argument("--hidden", required=True, help="comma-separated, e.g. 256,256")
    p.add_argument("--batch", type=int, default=256)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--seconds", type=float, default=1.0)
    args = p.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(1)
    sac = Sac(args.input, args.action, [int(h) for h in args.hidden.split(",")])
    b = args.batch
    s, s2 = torch.rand(b, args.input) * 2 - 1, torch.rand(b, args.input) * 2 - 1
    a = torch.rand(b, args.action) * 2 - 1
    r = (torch.rand(b) > 0.5).float()
    for _ in range(3):
        sac.update(s, a, r, r, s2)
    rates = []
    for _ in range(args.repeat):
        n, t0 = 0, time.perf_counter()
        while time.perf_counter() - t0 < args.seconds:
            sac.update(s, a, r, r, s2)
            n += 1
        rates.append(n / (time.perf_counter() - t0))
    print(f"{statistics.median(rates):.1f} {min(rates):.1f} {max(rates):.1f}")


if __name__ == "__main__":
    main()
