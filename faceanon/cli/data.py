"""``faceanon data``: generate the offline training dataset (DCGAN identities + FaceMesh part maps)."""

from __future__ import annotations

import shlex
import sys

import click

from faceanon.cli.common import user_errors


@click.group("data")
def data() -> None:
    """Generate the offline training dataset."""


@data.command("synth")
@click.option("--n", "n", type=click.IntRange(min=1), required=True, help="Number of samples to keep.")
@click.option("--out", "out", type=click.Path(file_okay=False), required=True, help="Dataset folder.")
@click.option("--seed", type=int, default=0, show_default=True,
              help="Sample i uses latent rng([seed, i]); other seeds give disjoint sets.")
@click.option("--size", type=click.Choice(["64", "128"]), default="64", show_default=True,
              help="Side S of the written crops (the DCGAN makes 64x64; 128 is upscaled).")
@click.option("--min-score", type=click.FloatRange(0, 1), default=0.9, show_default=True,
              help="Drop samples whose FaceMesh face-presence score is lower.")
@click.option("--batch", type=click.IntRange(min=1), default=64, show_default=True)
@click.option("--threads", type=click.IntRange(min=1), default=1, show_default=True, help="CPU threads.")
@click.option("--find-links", type=click.Path(exists=True, file_okay=False), default=None,
              help="Folder with already downloaded wheels (gan-face-generate, mediapipe) to use instead of PyPI.")
@user_errors
def synth(n: int, out: str, seed: int, size: str, min_score: float, batch: int, threads: int,
          find_links: str | None) -> None:
    """Write N labelled synthetic faces into OUT (images/, parts/, meta.jsonl, dataset.json).

    An interrupted run resumes where it stopped when started again with the same options.
    """
    from tqdm import tqdm

    from faceanon.datagen.synth import synthesize

    command = "faceanon data " + " ".join(shlex.quote(a) for a in sys.argv[sys.argv.index("synth"):]) \
        if "synth" in sys.argv else f"faceanon data synth --n {n} --out {out} --seed {seed} --size {size}"
    with tqdm(total=n, unit="face", desc="synth", file=sys.stderr) as bar:
        head, stats = synthesize(out, n, seed=seed, size=int(size), batch=batch, min_score=min_score,
                                 threads=threads, find_links=find_links, command=command, progress=bar.update)
        bar.n = head["n"]
        bar.refresh()
    click.echo(f"wrote {stats.written} samples ({stats.skipped} already there), dropped {stats.dropped} "
               f"untrusted, {stats.per_second:.1f} samples/s -> {out} (n={head['n']})", err=True)
