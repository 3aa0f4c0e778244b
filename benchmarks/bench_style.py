"""How much a natural run's style z is used: its KL and what z changes in the drawing.

    python benchmarks/bench_style.py runs/style/checkpoints/last.pt [runs/other/checkpoints/last.pt ...]

For each training checkpoint of a run with ``--z-dim`` (natural recipe), on 8 held-out crops
(``data/real128_heldout``, every 12th face) and their masks (seed 0):

* KL: E's KL to N(0, I) in nats, summed over z (mean over the crops), and how many dimensions carry
  more than 0.25 nat;
* E's mu over all held-out faces: median spread per dimension, and E's median σ (a spread near 0
  with σ near 1 is a collapsed E);
* mean |Δ| inside the mask, in grey levels (0-255): two draws of z from the fitted training
  distribution (what run time does; fitted here on the held-out faces), and E's own z against z = 0;
* L1 to the photo inside the mask with E's z and with z = 0 (E's z is closer when G^s uses it).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from faceanon.training import natural  # noqa: E402


@torch.no_grad()
def measure(checkpoint: Path, data: Path) -> dict[str, float]:
    st = natural.load_state(checkpoint)
    cfg = natural.NaturalConfig.from_dict(st["config"])
    if not cfg.z_dim:
        raise SystemExit(f"{checkpoint}: this run has no style z (--z-dim)")
    arch = cfg.arch_args()
    G_s, E = natural._build(arch["G_s"]).eval(), natural._build(arch["E"]).eval()
    G_s.load_state_dict(st["nets"]["G_s"], strict=False)  # runs before export have no z_mean / z_std
    E.load_state_dict(st["nets"]["E"])
    samples = natural.Samples([data], cfg.size)
    x, seg, _, mask = natural.make_batch(samples, np.arange(0, min(96, len(samples)), 12), cfg,
                                         np.random.default_rng(0))
    n = len(x)
    mu, logvar = E(x, mask)
    kl = (-0.5 * (1 + logvar - mu ** 2 - logvar.exp())).mean(0)
    xs, _, _, masks = natural.make_batch(samples, np.arange(len(samples)), cfg, np.random.default_rng(1))
    mus, logvars = E(xs, masks)
    mean, std = mus.mean(0), (mus.var(0, unbiased=False) + logvars.exp().mean(0)).sqrt()
    g = torch.Generator().manual_seed(0)
    za, zb = (mean + std * torch.randn(n, cfg.z_dim, generator=g) for _ in range(2))
    draw = lambda z: G_s(seg, x * (1 - mask), mask, z)  # noqa: E731
    a, b, own, zero = draw(za), draw(zb), draw(mu), draw(torch.zeros(n, cfg.z_dim))
    inside = mask.expand_as(a) > 0
    grey = lambda p, q: float((p - q).abs()[inside].mean() * 127.5)  # noqa: E731
    return {"step": st["step"], "kl": float(kl.sum()), "dims": int((kl > 0.25).sum()),
            "mu_spread": float(mus.std(0).median()), "sigma": float((0.5 * logvars).exp().median()),
            "two_draws": grey(a, b), "own_vs_zero": grey(own, zero), "l1_own": grey(own, x), "l1_zero": grey(zero, x)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoints", nargs="+", type=Path)
    ap.add_argument("--data", type=Path, default=Path("data/real128_heldout"))
    args = ap.parse_args()
    torch.set_num_threads(1)
    print("| checkpoint | step | KL (nats) | dims > 0.25 | mu spread | σ | two draws (grey) | E's z vs 0 | "
          "L1 E's z | L1 z = 0 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for ckpt in args.checkpoints:
        r = measure(ckpt, args.data)
        print(f"| {ckpt} | {r['step']} | {r['kl']:.2f} | {r['dims']} | {r['mu_spread']:.3f} | {r['sigma']:.3f} | "
              f"{r['two_draws']:.2f} | {r['own_vs_zero']:.2f} | {r['l1_own']:.2f} | {r['l1_zero']:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
