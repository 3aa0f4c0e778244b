"""``faceanon train`` (Algorithm 1) and ``faceanon export`` (generators → weights/).

Configuration precedence: TrainConfig defaults < ``--config file.json`` < (``--resume``: the run's
own config) < ``--set KEY=VALUE`` < the named flags.
"""

from __future__ import annotations

import json
import shlex
import sys
from pathlib import Path

import click

from faceanon.cli.common import existing, user_errors

_FLAGS = ("size", "steps", "batch_size", "seed", "ngf", "n_blocks", "nf", "z_dim", "spade_hidden", "ndf", "ndf_s",
          "vgg", "gan_mode_seg", "gan_mode_syn", "log_every", "image_every", "checkpoint_every")


def _parse_set(items: tuple[str, ...]) -> dict:
    from faceanon.errors import ConfigError

    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep:
            raise ConfigError(f"--set expects KEY=VALUE, got {item!r}")
        try:
            out[key.strip()] = json.loads(value)
        except ValueError:
            out[key.strip()] = value  # a bare string, e.g. --set gan_mode_syn=hinge
    return out


@click.command("train")
@click.option("--recipe", type=click.Choice(["paper", "natural"]), default="paper", show_default=True,
              help="paper: Algorithm 1 (G, F, D_X, D_Y, G^s, D^s). natural: the context G^s (sees the kept "
                   "background) and a supervised G, on real photos (`faceanon data real`); the default weights.")
@click.option("--data", "data", required=True, type=click.Path(), multiple=True,
              help="faceanon.parts/1 dataset folder, or a CelebAMask-HQ folder (converted once into the cache). "
                   "natural: repeat to train on several.")
@click.option("--out", "out", required=True, type=click.Path(file_okay=False), help="Run folder (RUN_DIR).")
@click.option("--config", "config_file", type=click.Path(),
              help="JSON file of TrainConfig fields.")
@click.option("--set", "sets", multiple=True, metavar="KEY=VALUE", help="Any TrainConfig field (JSON value).")
@click.option("--size", type=int, help="S, the square input size (64, 128, 256).")
@click.option("--steps", type=int, help="Total Algorithm-1 iterations.")
@click.option("--batch-size", "batch_size", type=int, help="Batch size (paper: 1).")
@click.option("--seed", type=int, help="Seed of initialization, sampling and noise.")
@click.option("--ngf", type=int, help="G / F base width.")
@click.option("--n-blocks", "n_blocks", type=int, help="G / F residual blocks.")
@click.option("--nf", type=int, help="G^s base width.")
@click.option("--z-dim", "z_dim", type=int, help="G^s noise size (0 = none).")
@click.option("--spade-hidden", "spade_hidden", type=int, help="SPADE modulation width.")
@click.option("--ndf", type=int, help="D_X / D_Y base width.")
@click.option("--ndf-s", "ndf_s", type=int, help="D^s base width.")
@click.option("--vgg", type=click.Choice(["vgg16", "tiny"]), help="ψ: ImageNet VGG16 or a tiny random one (smoke).")
@click.option("--gan-mode-seg", "gan_mode_seg", type=click.Choice(["log", "log_ns", "lsgan", "hinge"]))
@click.option("--gan-mode-syn", "gan_mode_syn", type=click.Choice(["log", "log_ns", "lsgan", "hinge"]))
@click.option("--log-every", "log_every", type=int)
@click.option("--image-every", "image_every", type=int)
@click.option("--checkpoint-every", "checkpoint_every", type=int)
@click.option("--device", default="auto", show_default=True, help="auto, cpu or cuda[:N].")
@click.option("--threads", type=int,
              help="CPU threads for torch (default: torch's choice). On a shared, busy CPU use 1: "
                   "OpenMP threads spinning against other jobs made steps ~30x slower here.")
@click.option("--resume", is_flag=True, help="Continue RUN_DIR/checkpoints/last.pt exactly where it stopped.")
@click.option("--init", "init", type=click.Path(), default=None,
              help="natural: start from the G.pt, G_s.pt and D_s.pt exported into this weights folder (e.g. "
                   "weights/), at their step, with fresh optimizers: continue the shipped weights on a new machine. "
                   "--size and --set given here win (--size 128 continues S = 64 weights at 128).")
@click.option("--celeba-crop", "celeba_crop", type=click.Choice(["detector", "center"]), default="detector",
              show_default=True, help="CelebAMask-HQ only: face-detector crops, or centred crops (aligned photos).")
@user_errors
def train(recipe, data, out, config_file, sets, device, threads, resume, init, celeba_crop, **flags):
    """Train G, F, D_X, D_Y, G^s and D^s_X,k with the paper's Algorithm 1.

    \b
    faceanon train --data data/faces64 --out runs/a --size 64 --steps 20000 --batch-size 4
    faceanon train --data data/faces64 --out runs/a --steps 40000 --resume
    faceanon train --recipe natural --data data/real128 --out runs/nat64 --steps 20000 --threads 1
    faceanon train --recipe natural --data data/real128 --out runs/nat64b --init weights --steps 6000
    faceanon train --recipe natural --data data/real128 --out runs/nat128 --init weights --size 128 --set vgg_size=128
    """
    for d in data:
        existing(d, "folder", "--data")  # before the seconds torch takes to import
    existing(config_file, "file", "--config")
    import torch
    from tqdm import tqdm

    if recipe == "natural":
        if threads:
            torch.set_num_threads(threads)
        existing(init, "folder", "--init")
        _train_natural(data, out, sets, resume, init, flags)
        return
    if len(data) > 1:
        from faceanon.errors import ConfigError

        raise ConfigError("the paper recipe trains on one --data folder")
    data = data[0]

    from faceanon.training.config import TrainConfig
    from faceanon.training.data import open_dataset
    from faceanon.training.loop import load_state
    from faceanon.training.loop import train as run_train

    if threads:
        torch.set_num_threads(threads)
    from faceanon.errors import ConfigError

    if resume and config_file:
        raise ConfigError("--resume continues with the run's own config; drop --config (flags may change steps)")
    values: dict = {}
    if config_file:
        values.update(TrainConfig.from_json(Path(config_file)).to_dict())
    if resume:
        values.update(load_state(Path(out) / "checkpoints" / "last.pt")["config"])
    values.update(_parse_set(sets))
    values.update({k: v for k, v in flags.items() if v is not None})
    cfg = TrainConfig.from_dict(values)

    prep = {}

    def prep_progress(done: int, total: int) -> None:
        if "bar" not in prep:
            prep["bar"] = tqdm(total=total, desc="preparing CelebAMask-HQ", unit="img", file=sys.stderr)
        prep["bar"].update(done - prep["bar"].n)

    dataset = open_dataset(data, cfg.size, celeba_crop=celeba_crop, progress=prep_progress)
    if "bar" in prep:
        prep["bar"].close()
    click.echo(f"faceanon: training on {len(dataset)} samples from {dataset.source} ({cfg.size}px)", err=True)
    bar = {}

    def on_step(step: int, logs: dict[str, float]) -> None:
        if "bar" not in bar:
            bar["bar"] = tqdm(total=cfg.steps, initial=step - 1, desc="train", unit="step", file=sys.stderr)
        b = bar["bar"]
        b.update(1)
        if step % cfg.log_every == 0:
            b.set_postfix({k.split("/")[0]: f"{v:.3f}" for k, v in logs.items() if k.endswith("/total")})

    command = shlex.join(["faceanon", *sys.argv[1:]])
    try:
        trainer = run_train(cfg, dataset, out, device=device, resume=resume, command=command, on_step=on_step)
    finally:
        if "bar" in bar:
            bar["bar"].close()
    click.echo(f"faceanon: {trainer.step} steps done; checkpoint {Path(out) / 'checkpoints' / 'last.pt'}; "
               f"export with: faceanon export {out}", err=True)


def _train_natural(data, out, sets, resume, init, flags) -> None:
    from tqdm import tqdm

    from faceanon.training import natural

    names = {"size": "size", "steps": "steps", "batch_size": "batch_size", "seed": "seed", "nf": "nf",
             "spade_hidden": "spade_hidden", "ndf_s": "ndf", "ngf": "ngf_G", "n_blocks": "n_blocks_G",
             "z_dim": "z_dim", "log_every": "log_every", "image_every": "image_every",
             "checkpoint_every": "checkpoint_every"}
    given = {**_parse_set(sets), **{names[k]: v for k, v in flags.items() if v is not None and k in names}}
    cfg = natural.NaturalConfig.from_dict({"datasets": list(data), **given})
    command = shlex.join(["faceanon", *sys.argv[1:]])
    bars: list = []  # opened at the first step, so a refused run prints its one error line only

    def on_step(step: int, logs: dict[str, float]) -> None:
        if not bars:
            bars.append(tqdm(total=cfg.steps, initial=step - 1, desc="train (natural)", unit="step", file=sys.stderr))
        bar = bars[0]
        bar.n = step
        if step % cfg.log_every == 0:
            bar.set_postfix({k: f"{v:.3f}" for k, v in logs.items() if k in ("G_s/l1", "G_s/vgg", "G_s/kl", "G/ce")})
        bar.refresh()

    try:
        tr = natural.train(cfg, out, resume=resume, init=Path(init) if init else None, command=command,
                           on_step=on_step, overrides=given)
    finally:
        for bar in bars:
            bar.close()
    click.echo(f"faceanon: {tr.step} steps done; checkpoint {Path(out) / 'checkpoints' / 'last.pt'}; "
               f"export with: faceanon export {out}", err=True)


@click.command("export")
@click.argument("run_dir", type=click.Path())
@click.option("--out", "out", type=click.Path(file_okay=False), help="Weights folder (default: weights/).")
@click.option("--checkpoint", type=click.Path(),
              help="A training checkpoint other than RUN_DIR/checkpoints/last.pt.")
@click.option("--fp32", is_flag=True, help="Store float32 tensors (default float16, half the size).")
@click.option("--no-manifest", "no_manifest", is_flag=True, help="Do not record the files in the folder's manifest.")
@user_errors
def export(run_dir, out, checkpoint, fp32, no_manifest):
    """Write G.pt and G_s.pt from RUN_DIR into weights/ (sha256 manifest entries) for --mode synth."""
    from faceanon import weights
    from faceanon.training.loop import export as run_export

    existing(run_dir, "folder", "RUN_DIR")
    existing(checkpoint, "file", "--checkpoint")
    target = Path(out) if out else weights.weights_dir()
    command = shlex.join(["faceanon", *sys.argv[1:]])
    from faceanon.training import natural

    if natural.is_natural_run(run_dir):
        paths = natural.export(run_dir, target, checkpoint=checkpoint, command=command, register=not no_manifest)
    else:
        paths = run_export(run_dir, target, checkpoint=checkpoint, fp16=not fp32, command=command,
                           register=not no_manifest)
    for p in paths:
        click.echo(f"faceanon: wrote {p} ({p.stat().st_size / 1e6:.2f} MB)", err=True)
    from faceanon import synthesis

    if any((target / f).exists() for f in synthesis.INT8_FILES.values()) and not synthesis.int8_installed(target):
        click.echo(f"faceanon: note: the int8 G / G^s in {target} were quantized from the previous generators and "
                   "are no longer used; run tools/quantize_generators.py to make them for these", err=True)
