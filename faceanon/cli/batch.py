"""Folder and multi-input runs of ``faceanon``: resume, parallel clips (``--jobs``) or Ray tasks
(``--ray``), one overall progress bar, ``faceanon-summary.jsonl``.

Each clip goes through the same per-clip path as a single input (:func:`faceanon.cli.anonymize.run_job`);
this module only decides which clips run where, and reports. The scheduling itself is in
:mod:`faceanon.batch` (library code, no printing).
"""

from __future__ import annotations

import contextlib
import io
import sys
import time
from pathlib import Path

import click

from faceanon import batch
from faceanon.batch import ClipResult

_STATE: dict = {}


class _Counting:
    """The anonymizer, with one ``tick(1)`` per processed frame (for the overall progress bar)."""

    def __init__(self, anonymizer, tick):
        self._anonymizer = anonymizer
        self._tick = tick

    def reset(self) -> None:
        self._anonymizer.reset()

    def process(self, frame):
        result = self._anonymizer.process(frame)
        self._tick(1)
        return result

    def finish(self, frame, faces, timings, **kw):
        return self.complete(self._anonymizer.prepare(frame, faces, timings, **kw))

    def complete(self, prepared):  # pipeline.run's last step per frame
        result = self._anonymizer.complete(prepared)
        self._tick(1)
        return result

    def __call__(self, frame):
        return self.process(frame).frame

    def __getattr__(self, name):
        return getattr(self._anonymizer, name)


def setup(arg: dict, video_anonymizer=None) -> None:
    """Prepare this process for clips: thread limits, the anonymizer (built here unless given)."""
    batch.set_threads(arg.get("threads"))
    _STATE.clear()
    _STATE.update(arg)
    if video_anonymizer is None:
        from faceanon.pipeline import load_anonymizer

        video_anonymizer = load_anonymizer(**arg["load"], threads=arg.get("threads"), detect_workers=None)
    _STATE["video"] = video_anonymizer
    _STATE["image"] = None


def _image_anonymizer():
    if _STATE["image"] is None:
        from faceanon.pipeline import load_anonymizer

        # Images are independent: no tracker, so nothing is held over from another file.
        _STATE["image"] = load_anonymizer(**{**_STATE["load"], "mode": _STATE["video"].mode}, tracking=False,
                                          threads=_STATE.get("threads"))
    return _STATE["image"]


def process_clip(job, tick) -> ClipResult:
    """Anonymize one input with the per-clip path, record its completion, return what happened."""
    from faceanon.cli.anonymize import run_job

    if job.kind == "bag":
        return _process_bag(job, tick)
    anonymizer = _image_anonymizer() if job.kind == "image" else _STATE["video"]
    captured = io.StringIO()
    start = time.perf_counter()
    # run_job's own lines (warnings) go into the clip's record instead of through the bar.
    with contextlib.redirect_stderr(captured):
        progress = run_job(job, _Counting(anonymizer, tick), _STATE["opts"], True)
    warnings = [line.split("warning:", 1)[-1].strip() for line in captured.getvalue().splitlines() if line.strip()]
    result = ClipResult(job.source, job.target, "done", frames=progress.frames, faces=progress.faces,
                        held=progress.held, fallbacks=progress.fallbacks, fps=progress.fps,
                        seconds=time.perf_counter() - start, warnings=warnings)
    batch.write_record(job, _STATE["settings"], result)
    return result


def _process_bag(job, tick) -> ClipResult:
    from faceanon.cli.bag import run_bag

    start = time.perf_counter()
    r = run_bag(job, _STATE["video"], topics=_STATE["opts"]["topics"], overwrite=True, quiet=True, tick=tick)
    warnings = [f"image topic {t} left out ({n} messages)" for t, n in sorted(r.left_out.items())]
    seconds = time.perf_counter() - start
    result = ClipResult(job.source, job.target, "done", frames=r.frames, faces=r.faces,
                        held=sum(s.held for s in r.images.values()),
                        fallbacks=sum(s.fallbacks for s in r.images.values()),
                        fps=r.frames / seconds if seconds > 0 else 0.0, seconds=seconds, warnings=warnings)
    batch.write_record(job, _STATE["settings"], result)
    return result


def summary_path(inputs: tuple[str, ...], output: str | None, jobs) -> Path | None:
    """Where ``faceanon-summary.jsonl`` goes: the output folder (-o DIR, or the one folder input's
    default ``DIR_anonymized``); None when outputs go beside several inputs."""
    from faceanon import media

    if output is not None and output != "-":
        return Path(output) / batch.SUMMARY_NAME
    if len(inputs) == 1 and media.classify(inputs[0]) == "dir":
        return media.default_output(Path(inputs[0])) / batch.SUMMARY_NAME
    return None


def run_many(jobs, *, setup_arg: dict, video_anonymizer, overwrite: bool, n_jobs: int | None, threads: int | None,
             ray: str | None, device: str, summary: Path | None, quiet: bool) -> tuple[int, int]:
    """Run every job; returns (failed, total). Prints one line per finished clip (unless quiet),
    the skipped count and a closing line; writes the summary even when interrupted."""
    from tqdm import tqdm

    plan = batch.plan_resume(jobs, setup_arg["settings"], overwrite)
    say = (lambda msg: None) if quiet else (lambda msg: tqdm.write(msg, file=sys.stderr))
    if plan.skipped:
        say(f"faceanon: {len(plan.skipped)} of {len(jobs)} outputs are already complete, skipped "
            "(--overwrite redoes them)")
    if plan.redo:
        say(f"faceanon: {plan.redo} existing output(s) not recorded as complete for these settings "
            "(interrupted, made with other settings, or changed since): redoing them")
    if ray is not None and plan.todo:
        batch.ray_connect(ray)  # a cluster that cannot be reached fails here, in one line
    results: dict[str, ClipResult] = {r.output: r for r in plan.skipped}
    bar = None if quiet or not plan.todo else tqdm(total=len(plan.todo), unit="clip", desc="faceanon",
                                                   file=sys.stderr, dynamic_ncols=True)
    frames = [0]
    start = time.perf_counter()
    shown = [0.0]

    def on_event(kind: str, payload) -> None:
        if kind == "frames":
            frames[0] += payload
            now = time.perf_counter()
            if bar is not None and now - shown[0] > 0.5:
                shown[0] = now
                bar.set_postfix(frames=frames[0], fps=f"{frames[0] / max(1e-6, now - start):.1f}")
            return
        r: ClipResult = payload
        results[r.output] = r
        if r.status == "failed":
            tqdm.write(f"faceanon: error: {r.error}", file=sys.stderr)  # printed even with -q
        elif r.status == "done":
            extra = f", {r.fallbacks} blurred instead of synthesized" if r.fallbacks else ""
            extra += "".join(f"; warning: {w}" for w in r.warnings)
            say(f"faceanon: {Path(r.input).name} -> {r.output}: {r.frames} frames, {r.faces} faces{extra}, "
                f"{r.fps:.1f} fps")
        if bar is not None:
            bar.update(1)

    workers, per_worker = batch.split_cores(n_jobs, len(plan.todo), threads)
    try:
        if ray is not None:
            del video_anonymizer
            arg = {**setup_arg, "threads": threads or 1}
            batch.run_ray(plan.todo, ray, setup, arg, process_clip, on_event, num_cpus=threads or 1,
                          num_gpus=1 if device == "cuda" else 0)
        elif workers == 1 or not plan.todo:
            setup({**setup_arg, "threads": threads}, video_anonymizer)
            batch.run_inline(plan.todo, process_clip, on_event)
        else:
            del video_anonymizer
            batch.run_processes(plan.todo, workers, setup, {**setup_arg, "threads": per_worker}, process_clip,
                                on_event)
    finally:
        if bar is not None:
            bar.close()
        ordered = [results.get(j.target) or ClipResult(j.source, j.target, "interrupted", error="not finished")
                   for j in jobs]
        if summary is not None:
            batch.write_summary(summary, ordered)
    failed = sum(r.status == "failed" for r in ordered)
    done = sum(r.status == "done" for r in ordered)
    if not quiet:
        where = f"; summary {summary}" if summary is not None else ""
        click.echo(f"faceanon: {len(jobs)} inputs: {done} anonymized, {len(plan.skipped)} skipped (already "
                   f"complete), {failed} failed; {sum(r.frames for r in ordered)} frames, "
                   f"{sum(r.faces for r in ordered)} faces{where}", err=True)
    return failed, len(jobs)
