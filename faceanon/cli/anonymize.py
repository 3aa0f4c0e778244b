"""``faceanon [anonymize] INPUT... [-o OUT]``: the main job.

Outputs are written to a temporary file beside the target and renamed when complete. Ctrl-C (or
any error) while a file is being written removes its temporary file: an interrupted run leaves
the files it finished, and none half-written. The input is never overwritten.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path

import click

from faceanon.cli.common import fail, user_errors
from faceanon.config import MODES, PICK, SYNTH_EVERY, SYNTH_PRECISION, resolve_detect_every
from faceanon.errors import ConfigError, FaceanonError, InputError, OutputError

STREAM_KINDS = ("camera", "url", "stdin")


@dataclass
class Job:
    source: str  # what open_source gets
    target: str  # output path or "-"
    kind: str  # video | image | camera | url | stdin
    label: str  # for messages


def input_kind(spec: str) -> str:
    """:func:`faceanon.media.classify`, plus ``"bag"`` for ROS bags (a ROS 2 bag is a folder)."""
    from faceanon import media
    from faceanon.media import rosbag

    return "bag" if rosbag.is_bag(spec) else media.classify(spec)


def is_many(inputs: tuple[str, ...]) -> bool:
    """Several inputs or a folder: a batch run (resumable, summary, --jobs / --ray)."""
    return len(inputs) > 1 or any(input_kind(i) == "dir" for i in inputs)


def plan_jobs(inputs: tuple[str, ...], output: str | None, overwrite: bool) -> list[Job]:
    """Turn INPUT... and -o into (source, target) jobs, refusing what must not be done. A single
    input refuses an existing output without ``overwrite``; a batch leaves that to the resume rule."""
    from faceanon import media

    kinds = [input_kind(i) for i in inputs]
    if "stdin" in kinds and len(inputs) > 1:
        raise ConfigError("'-' (stdin) cannot be combined with other inputs")
    many = len(inputs) > 1 or "dir" in kinds
    if output == "-" and many:
        raise ConfigError("-o - (stdout) takes a single input, not several or a folder")
    if many and output is not None and Path(output).suffix and not Path(output).is_dir():
        raise ConfigError(f"-o {output}: with several inputs or a folder, -o must be a folder")
    jobs: list[Job] = []
    made: list[bool] = []  # per job: may check_output create the target's folder?
    for spec, kind in zip(inputs, kinds):
        if kind == "dir":
            root = Path(spec)
            out_root = Path(output) if output else media.default_output(root)
            files = media.list_media(root, bags=True)
            if not files:
                raise InputError(f"input {spec}: folder holds no images, videos or ROS bags")
            for f in files:
                # Don't re-anonymize our own outputs when -o lies inside the input folder.
                if out_root.resolve() in f.resolve().parents:
                    continue
                if input_kind(str(f)) == "bag":  # mirrored under the same name (ROS 2: a folder)
                    jobs.append(Job(str(f), str(out_root / f.relative_to(root)), "bag", str(f.relative_to(root))))
                else:
                    target = media.mirrored_output(f, root, out_root)
                    jobs.append(Job(str(f), str(target), media.classify(str(f)), str(f.relative_to(root))))
                made.append(True)
        elif kind == "bag":
            from faceanon.media import rosbag

            if not Path(spec).exists():
                raise InputError(f"input {spec}: no such file")
            if output is None:
                target = str(rosbag.default_output(spec))
            elif many or (Path(output).is_dir() and not rosbag.is_bag(output)):
                target = str(Path(output) / rosbag.default_output(spec).name)
            else:
                target = output
            jobs.append(Job(spec, target, kind, spec))
            made.append(many)
        elif kind in STREAM_KINDS:
            if output is None:
                raise ConfigError(f"{spec}: a camera, stream or stdin input needs -o OUT (a file, or - for stdout)")
            jobs.append(Job(spec, output, kind, spec))
            made.append(False)
        else:
            if not Path(spec).exists():
                raise InputError(f"input {spec}: no such file")
            if output is None:
                target = str(media.default_output(Path(spec)))
            elif many or Path(output).is_dir():
                target = str(Path(output) / media.default_output(Path(spec)).name)
            else:
                target = output
            jobs.append(Job(spec, target, kind, spec))
            made.append(many)
    real_inputs = [j.source for j in jobs if j.kind not in STREAM_KINDS]
    for j, make_dirs in zip(jobs, made):
        if j.target == "-":
            continue
        if j.kind == "bag":  # a ROS 2 bag is a folder: media.rosbag checks its own target
            if make_dirs:
                Path(j.target).parent.mkdir(parents=True, exist_ok=True)
        else:
            media.check_output(j.target, real_inputs, make_dirs=make_dirs)
        # Several inputs or a folder resume instead (faceanon.batch: complete outputs are skipped).
        if Path(j.target).exists() and not overwrite and not many:
            raise OutputError(f"{j.target} already exists (use --overwrite to replace it)")
    return jobs


class Progress:
    """tqdm bar (frames, fps) plus face counters for one job."""

    def __init__(self, job: Job, total: int | None, quiet: bool):
        from tqdm import tqdm

        self.frames = self.faces = self.held = self.fallbacks = 0
        self.start = time.perf_counter()
        self.bar = None
        if not quiet:
            self.bar = tqdm(total=total, desc=Path(job.label).name[:40], unit="frame", dynamic_ncols=True,
                            file=sys.stderr, leave=False)

    def __call__(self, result) -> None:
        self.frames += 1
        self.faces += len(result.regions) - result.held
        self.held += result.held
        self.fallbacks += result.fallbacks
        if self.bar is not None:
            self.bar.update(1)
            if self.frames % 10 == 0:
                self.bar.set_postfix(faces=self.faces, refresh=False)

    def close(self) -> float:
        if self.bar is not None:
            self.bar.close()
        elapsed = time.perf_counter() - self.start
        self.fps = self.frames / elapsed if elapsed > 0 else 0.0
        return self.fps


def run_job(job: Job, anonymizer, opts: dict, quiet: bool) -> Progress:
    """Anonymize one input into its target; returns its counters (frames, faces, held, fallbacks,
    fps). ``anonymizer`` may be a zero-argument callable that loads it: it is called only once the
    source has opened, so a bad input fails before torch and the weights are loaded.

    A file with several video streams (drones: wide + zoom, thermal) has each one anonymized: the
    streams after the first into hidden files beside the target, then the first, into the target,
    with those copied in; the hidden files are removed whatever happens."""
    from faceanon import media

    source = media.open_source(job.source, size=opts["size"], fps=opts["fps"], input_format=opts["input_format"],
                               strict=opts.get("strict", False))
    n_streams = source.info.extra.get("video_streams", 1) if job.kind == "video" else 1
    if n_streams <= 1:
        return _run_stream(job, source, anonymizer, opts, quiet)
    target = Path(job.target)
    extras: list[Path] = []
    try:
        with source:  # opened first only to fail fast; streams 1.. are anonymized before it
            pass
        for k in range(1, n_streams):
            extra = target.with_name(f".{target.stem}.video{k}{target.suffix}")
            sub = Job(job.source, str(extra), job.kind, f"{job.label} (video stream {k})")
            extras.append(extra)
            src_k = media.open_source(job.source, strict=opts.get("strict", False), stream=k)
            _run_stream(sub, src_k, anonymizer, {**opts, "no_audio": True, "keep_metadata": False}, quiet)
        source = media.open_source(job.source, size=opts["size"], fps=opts["fps"],
                                   input_format=opts["input_format"], strict=opts.get("strict", False))
        return _run_stream(job, source, anonymizer, opts, quiet, extra_video=extras)
    finally:
        for extra in extras:
            extra.unlink(missing_ok=True)


def _run_stream(job: Job, source, anonymizer, opts: dict, quiet: bool, extra_video=()) -> Progress:
    from faceanon import media, pipeline

    with source:
        if callable(anonymizer) and not hasattr(anonymizer, "process"):
            anonymizer = anonymizer()
        info = source.info
        audio = None if opts["no_audio"] or job.kind in STREAM_KINDS else job.source
        meta = job.source if opts.get("keep_metadata") and job.kind not in STREAM_KINDS else None
        sink = media.open_sink(job.target, info, audio_from=audio, crf=opts["crf"], codec=opts["codec"],
                               fmt=opts["output_format"], timeline=getattr(source, "timeline", None),
                               metadata_from=meta, **({"extra_video": extra_video} if extra_video else {}))
        padded = getattr(sink, "padded_size", None)
        if padded:
            click.echo(f"faceanon: note: {job.label}: {info.width}x{info.height} is written as {padded[0]}x{padded[1]} "
                       "(H.264 4:2:0 needs even sizes: padded by 1 px)", err=True)
        progress = Progress(job, info.n_frames, quiet or job.target == "-" and not sys.stderr.isatty())
        try:
            with sink:
                n = pipeline.run(source, anonymizer, sink, progress)
        finally:
            fps = progress.close()
    if n == 0:
        raise InputError(f"{job.label}: no frames could be read")
    damaged = getattr(source, "damaged", 0)
    if damaged:
        lost = source.damaged_missing
        how = f"{lost} could not be decoded and repeat the frame before them" if lost else ""
        concealed = damaged - lost
        how += (", " if how else "") + (f"{concealed} decoded with errors" if concealed else "")
        click.echo(f"faceanon: warning: {job.label}: {damaged} of {n} frames damaged ({how}); every frame that "
                   "decoded was anonymized (--strict refuses damaged input)", err=True)
    if not quiet and job.target != "-":
        extra = f", {progress.held} held by the tracker" if progress.held else ""
        why = "too small, at the frame edge or failed for synthesis"
        extra += f", {progress.fallbacks} blurred ({why})" if progress.fallbacks else ""
        click.echo(f"faceanon: {job.label} -> {job.target}: {n} frames, {progress.faces} faces{extra}, "
                   f"{fps:.1f} fps", err=True)
    return progress


@click.command(context_settings={"help_option_names": ["-h", "--help"]})
@click.argument("inputs", nargs=-1, required=True, metavar="INPUT...")
@click.option("-o", "--output", default=None, metavar="OUT",
              help="Output file or folder; '-' writes y4m (or raw) frames to stdout. "
                   "Default: <stem>_anonymized<ext> beside each input.")
@click.option("--mode", type=click.Choice(("auto", *MODES)), default="auto", show_default=True,
              help="synth: new faces by G^s∘G (needs generator weights); auto: synth when installed, else blur.")
@click.option("--threshold", type=float, default=0.5, show_default=True, help="Detector score threshold.")
@click.option("--mask-scale", type=float, default=1.3, show_default=True,
              help="Grow each face box by this factor before anonymizing.")
@click.option("--detect-size", type=int, default=None,
              help="Detect on the frame downscaled to this longer side (px); output keeps full resolution.")
@click.option("--tile", type=click.Choice(("auto", "on", "off")), default="auto", show_default=True,
              help="Small (distant) faces: auto rechecks weak small candidates upscaled (~20 px at 1080p); "
                   "on adds 2x tiles (~16 px, ~7x slower); off is one plain pass (~30 px).")
@click.option("--parts", type=click.Choice(("auto", "donor", "own")), default="auto", show_default=True,
              help="synth mode: eyes, brows, nose and mouth of the new face from a synthetic donor fitted into "
                   "the face's outline (donor; auto when installed) or from G's map of the face itself (own, "
                   "the paper; keeps more of the identity).")
@click.option("--pick", type=int, default=PICK, show_default=True, metavar="N",
              help="synth mode, donor parts: give each new face the donor a face recogniser predicts least like "
                   "the original; N > 1 draws the N predicted least like it and keeps the drawing least like "
                   "the original (once per tracked face); 0: no recogniser.")
@click.option("--synth-precision", "synth_precision", type=click.Choice(("auto", "int8", "float")),
              default=SYNTH_PRECISION, show_default=True,
              help="synth mode, CPU: G and G^s in float (bf16 / fp32) or int8 (~1.3-1.4x faster per face on "
                   "a CPU with VNNI, but blotchier skin); auto: int8 where the CPU has VNNI or AMX-INT8 and "
                   "the int8 weights are installed.")
@click.option("--min-synth-size", "min_synth", type=int, default=None, metavar="PX",
              help="synth mode: faces shorter than this are blurred, not synthesized (default 48 with donor "
                   "parts, 64 with own: smaller synthesized faces stay too recognizable, see weights/README.md).")
@click.option("--synth-every", "synth_every", type=int, default=SYNTH_EVERY, show_default=True,
              metavar="N", help="synth mode, video: G/G^s redraw each tracked face every N frames; in between "
                               "its last drawing is pasted into the current crop, and a still face "
                               "keeps it until its crop changes (1: every frame, slowest).")
@click.option("--detect-every", "detect_every", type=int, default=None, metavar="N",
              help="Video: run the detector on every N-th frame (at least every 2nd while the camera moves, and "
                   "on every frame after a cut or a fast pan); a frame between covers every face found on "
                   "either side of it, along its path, with the camera's motion and without it. Default 2. "
                   "synth takes 1 or 2, and detects every frame while the camera moves or a face moves "
                   "fast; its frames between draw each tracked face between its detections.")
@click.option("--r-thr", type=float, default=None, help="R_thr: face/crop ratio where repeated detection stops.")
@click.option("--device", type=click.Choice(("auto", "cpu", "cuda")), default="auto", show_default=True)
@click.option("--draw", is_flag=True, help="Draw boxes, scores and track ids (debugging).")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed for synthesized faces.")
@click.option("--no-audio", is_flag=True, help="Drop the audio track (copied by default).")
@click.option("--crf", type=int, default=18, show_default=True, help="x264 quality (lower is better).")
@click.option("--codec", default="libx264", show_default=True, help="ffmpeg video encoder for video outputs.")
@click.option("--size", "size", default=None, metavar="WxH", help="Frame size of raw stdin input.")
@click.option("--fps", type=float, default=None, help="Frame rate of raw stdin input (or to force for cameras).")
@click.option("--input-format", type=click.Choice(("y4m", "raw")), default=None,
              help="Format of '-' stdin input (default: y4m, detected from its header).")
@click.option("--output-format", type=click.Choice(("y4m", "raw")), default=None,
              help="Format of '-o -' stdout output (default y4m).")
@click.option("--strict", is_flag=True,
              help="Refuse a damaged input (truncated, corrupt frames) instead of anonymizing the frames that decode.")
@click.option("--keep-metadata", is_flag=True,
              help="Copy the input's metadata (tags such as GPS location, device, dates) into the output; "
                   "by default none is copied.")
@click.option("--topics", multiple=True, metavar="T1,T2",
              help="ROS bags: the image topics to anonymize (default: every sensor_msgs/Image and "
                   "CompressedImage topic); image topics not chosen are left out of the output.")
@click.option("--overwrite", is_flag=True,
              help="Replace outputs that already exist (a folder run otherwise skips the complete ones).")
@click.option("--jobs", "-j", "n_jobs", type=int, default=None, metavar="N",
              help="Folders / several inputs: clips in N parallel processes (default: one per CPU core).")
@click.option("--threads", type=int, default=None, metavar="N",
              help="CPU threads per clip (default: cores / --jobs; 1 per Ray task).")
@click.option("--ray", "ray_address", default=None, metavar="auto|local|ADDRESS",
              help="Folders / several inputs: one Ray task per clip on a cluster (auto: the cluster this "
                   "node joined with `ray start`; local: start Ray here; or ray://HEAD:10001). Needs faceanon[ray].")
@click.option("-q", "--quiet", is_flag=True, help="No progress bar or summary.")
@user_errors
def anonymize(inputs, output, mode, threshold, mask_scale, detect_size, tile, parts, pick, synth_precision, min_synth,
              synth_every,
              detect_every, r_thr, device, draw, seed, no_audio, crf, codec, size, fps, input_format, output_format,
              strict, keep_metadata, topics, overwrite, n_jobs, threads, ray_address, quiet):
    """Anonymize every face in INPUT: video files, images, folders (recursive), cameras
    (cam:0, /dev/video0), stream URLs (rtsp://, http://), ROS bags, or '-' for frames on stdin."""
    from faceanon.cli.bag import parse_topics
    from faceanon.media import parse_size

    opts = {"size": None if size is None else parse_size(size), "fps": fps, "input_format": input_format,
            "no_audio": no_audio, "crf": crf, "codec": codec, "output_format": output_format, "strict": strict,
            "keep_metadata": keep_metadata, "topics": parse_topics(topics), "overwrite": overwrite}
    if synth_every < 1:
        raise ConfigError(f"--synth-every must be at least 1, got {synth_every}")
    if pick < 0:
        raise ConfigError(f"--pick must be 0 (off) or more, got {pick}")
    if detect_every is not None:
        resolve_detect_every(mode, detect_every)  # checks the value before anything loads
    jobs = plan_jobs(inputs, output, overwrite)
    many = is_many(inputs)
    if n_jobs is not None and ray_address is not None:
        raise ConfigError("--jobs runs clips on this machine, --ray on a cluster: give one of them")
    if many:
        from faceanon import batch

        batch.split_cores(n_jobs, len(jobs), threads)  # checks the values before anything loads
        if threads is not None and ray_address is None:
            batch.set_threads(threads)
    kw = {"parts": parts, "pick": pick, "synth_every": synth_every, "synth_precision": synth_precision,
          **({} if detect_every is None else {"detect_every": detect_every}),
          **({} if r_thr is None else {"r_thr": r_thr}),
          **({} if min_synth is None else {"min_synth_px": min_synth})}
    load = dict(device=device, threshold=threshold, mask_scale=mask_scale, detect_size=detect_size, tile=tile,
                seed=seed, draw=draw, **kw)
    loaded: dict[str, object] = {}

    def video_anon():
        # Loaded once, when the first source has opened (a bad input fails before torch loads).
        if "video" not in loaded:
            from faceanon.pipeline import load_anonymizer

            anon = load_anonymizer(mode, **load, threads=threads, detect_workers=None)
            if anon.mode == "synth" and getattr(anon.synthesizer, "donors", None) is None:
                click.echo("faceanon: warning: synthesizing from G's own part maps (--parts own, or no "
                           "donor_parts.npz): these keep more of each face's identity, see weights/README.md",
                           err=True)
            loaded["video"] = anon
        return loaded["video"]

    def image_anon():
        # Images are independent: no tracker, so nothing is held over from another file.
        if "image" not in loaded:
            from faceanon.pipeline import load_anonymizer

            loaded["image"] = load_anonymizer(video_anon().mode, **load, threads=threads, tracking=False)
        return loaded["image"]

    if many:
        from faceanon import __version__
        from faceanon.cli import batch as cli_batch

        anon = video_anon()
        # What an output's completion record must match for a rerun to skip it.
        settings = {"version": __version__, "mode": anon.mode, **load, "no_audio": no_audio, "crf": crf,
                    "codec": codec, "topics": opts["topics"], "strict": strict, "keep_metadata": keep_metadata}
        settings.pop("device")
        setup_arg = {"load": {**load, "mode": anon.mode}, "opts": opts, "settings": settings}
        failures, total = cli_batch.run_many(
            jobs, setup_arg=setup_arg, video_anonymizer=anon, overwrite=overwrite, n_jobs=n_jobs,
            threads=threads, ray=ray_address, device=device, summary=cli_batch.summary_path(inputs, output, jobs),
            quiet=quiet)
        if failures:
            fail(f"{failures} of {total} inputs failed (see above)", 2)
        return
    failures = 0
    for job in jobs:
        anon = image_anon if job.kind == "image" else video_anon
        try:
            if job.kind == "bag":
                from faceanon.cli.bag import run_bag

                run_bag(job, video_anon(), topics=opts["topics"], overwrite=overwrite, quiet=quiet)
            else:
                run_job(job, anon, opts, quiet)
        except FaceanonError as e:
            if len(jobs) == 1:
                raise
            failures += 1
            click.echo(f"faceanon: error: {' '.join(str(e).split())}", err=True)
    if failures:
        fail(f"{failures} of {len(jobs)} inputs failed (see above)", 2)
