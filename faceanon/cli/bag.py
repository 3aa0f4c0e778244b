"""``faceanon flight.bag -o flight_anonymized.bag``: ROS bags (see :mod:`faceanon.media.rosbag`)."""

from __future__ import annotations

import copy
import sys
from pathlib import Path

import click


def topic_anonymizers(base):
    """``make_anonymizer(topic)``: per image topic a copy of ``base`` that shares its detector and
    generators but has its own tracker (its own track ids, holds and reset)."""
    from faceanon.tracking import Tracker

    def make(topic: str):
        anon = copy.copy(base)
        if base.tracker is not None:
            anon.tracker = Tracker(base.tracker.config)
        return anon

    return make


def parse_topics(values: tuple[str, ...]) -> list[str] | None:
    topics = [t.strip() for v in values for t in v.split(",") if t.strip()]
    return topics or None


def run_bag(job, anonymizer, *, topics: list[str] | None, overwrite: bool, quiet: bool, tick=None):
    """Anonymize one bag; returns :class:`faceanon.media.rosbag.BagResult`. Prints its summary
    line (and a progress bar) unless ``quiet``."""
    from tqdm import tqdm

    from faceanon.media import rosbag

    bar = None

    def progress(topic, result) -> None:
        nonlocal bar
        if bar is None and not quiet:  # made at the first image, after the bag's checks passed
            bar = tqdm(desc=Path(job.label).name[:40], unit="img", file=sys.stderr, dynamic_ncols=True, leave=False)
        if bar is not None:
            bar.update(1)
        if tick is not None:
            tick(1)

    try:
        result = rosbag.anonymize_bag(job.source, job.target, topic_anonymizers(anonymizer), topics=topics,
                                      overwrite=overwrite, progress=progress)
    finally:
        if bar is not None:
            bar.close()
    if not quiet:
        parts = [f"{t}: {s.messages} images, {s.faces} faces" + (f" ({s.fallbacks} blurred)" if s.fallbacks else "")
                 for t, s in result.images.items()]
        click.echo(f"faceanon: {job.label} -> {job.target}: {'; '.join(parts) or 'no image topics'}; "
                   f"{result.copied} other messages copied unchanged", err=True)
        if result.left_out:
            left = ", ".join(f"{t} ({n})" for t, n in sorted(result.left_out.items()))
            click.echo(f"faceanon: warning: image topics not in --topics were left out: {left}", err=True)
    return result
