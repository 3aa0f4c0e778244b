"""``faceanon eval ORIGINAL ANONYMIZED`` and ``faceanon eval --run INPUT``: the evidence that the
faces are gone and the rest of the picture is not (paper §IV).

Writes ``REPORT/report.json`` and ``REPORT/report.md`` (+ PNG crops and plots in
``REPORT/{crops,leaks,plots}/``, whose old PNGs are removed first) and prints a short summary.
Identity and leaks need the ``eval`` extra (dlib); without it they are reported as not measured
and a warning says so (``--require-identity`` makes that an error).
"""

from __future__ import annotations

import shlex
import sys
from dataclasses import replace
from pathlib import Path

import click

from faceanon.cli.common import user_errors
from faceanon.config import MODES
from faceanon.errors import ConfigError, OutputError


class _Bars:
    """One tqdm bar per file (stderr), created lazily by the progress callback."""

    def __init__(self, quiet: bool):
        self.quiet, self.bar, self.name = quiet, None, None

    def __call__(self, name: str, done: int, total: int | None) -> None:
        if self.quiet:
            return
        from tqdm import tqdm

        if name != self.name:
            self.close()
            self.name = name
            self.bar = tqdm(total=total, desc=Path(name).name[:40], unit="frame", file=sys.stderr,
                            dynamic_ncols=True, leave=False)
        self.bar.update(done - self.bar.n)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def _check_report_dir(report: Path, inputs: list[Path]) -> None:
    r = report.resolve()
    for p in inputs:
        q = p.resolve()
        if r == q or (q.is_dir() and q in r.parents):
            raise OutputError(f"report folder {report} is (inside) the input {p}: choose another -r")
    if report.exists() and not report.is_dir():
        raise OutputError(f"report folder {report} exists and is not a folder")


def _command_line() -> str | None:
    """The command as typed (for the report), when this process is the ``faceanon eval`` CLI."""
    argv = sys.argv
    if "eval" not in argv[1:2]:
        return None  # called from Python (tests, a library user): argv is someone else's
    return "faceanon eval " + " ".join(shlex.quote(a) for a in argv[2:])


def _clear_old_pngs(report: Path) -> None:
    """Remove the PNGs an earlier report left in REPORT/{crops,leaks,plots} (they would be mixed
    up with this run's); nothing else in the folder is touched."""
    for sub in ("crops", "leaks", "plots"):
        d = report / sub
        if d.is_dir():
            for f in d.glob("*.png"):
                f.unlink()


def _summary_lines(rep: dict, json_path: Path, md_path: Path) -> list[str]:
    s = rep["summary"]

    def pct(v):
        return "n/a" if v is None else f"{100 * v:.1f}%"

    lines = [f"{s['items']} file(s), {s['frames']} frame(s), {s['faces']} original face(s)"]
    if s["leaks"] is None:
        lines.append("leaks: NOT CHECKED (dlib missing)")
    else:
        lines.append(f"leaks: {s['leaks']}")
    if s["mean_distance"] is not None:
        lines.append(f"mean distance original<->anonymized: {s['mean_distance']:.3f}; "
                     f"re-identified (d < {rep['identity']['reid_threshold']}): {pct(s['reid_rate'])}")
    crit = rep["identity"]["criterion"]
    if crit.get("identities"):
        sp, dp = crit["same_person"]["mean"], crit["different_people"]["mean"]
        lines.append("criterion: same person " + ("n/a" if sp is None else f"{sp:.3f}")
                     + ", different people " + ("n/a" if dp is None else f"{dp:.3f}"))
    lines.append(f"ORB keypoints matched: outside faces {pct(s['orb_outside_matched'])} "
                 f"(beyond patch reach {pct(s.get('orb_outside_far_matched'))}), inside {pct(s['orb_inside_matched'])}")
    if s["background"]:
        lines.append(f"pixels outside face regions: {s['background']}")
    if rep.get("vo"):
        vo = rep["vo"]
        rot = vo["rotation_error_deg_mean"]
        tr = vo["translation_error_deg_median"]
        lines.append("VO original vs anonymized: rotation error mean "
                     + ("n/a" if rot is None else f"{rot:.2f} deg")
                     + ", translation direction error median " + ("n/a" if tr is None else f"{tr:.2f} deg"))
    if rep.get("speed") and rep["speed"]["fps"]:
        sp = rep["speed"]
        per_face = sp["replace_ms_per_face"]
        lines.append(f"speed: {sp['fps']:.2f} fps end to end"
                     + ("" if per_face is None else f", {per_face:.1f} ms per face (replace)"))
    lines.append(f"report: {md_path} (+ {json_path.name})")
    return lines


@click.command("eval", context_settings={"help_option_names": ["-h", "--help"]})
@click.argument("paths", nargs=-1, metavar="ORIGINAL ANONYMIZED | --run INPUT")
@click.option("--run", "run_input", is_flag=True,
              help="Anonymize INPUT (file or folder) with the pipeline first, then evaluate what it returns.")
@click.option("-r", "--report", "report_dir", default="faceanon-eval", show_default=True, metavar="DIR",
              help="Folder for report.json, report.md and the PNGs.")
@click.option("-o", "--output", default=None, metavar="OUT",
              help="With --run: also write the anonymized file (or folder) here.")
@click.option("--overwrite", is_flag=True, help="With -o: replace outputs that already exist.")
@click.option("--mode", type=click.Choice(("auto", *MODES)), default="auto", show_default=True,
              help="With --run: anonymization mode.")
@click.option("--device", type=click.Choice(("auto", "cpu", "cuda")), default="auto", show_default=True)
@click.option("--threshold", type=float, default=0.5, show_default=True, help="Pipeline detector threshold.")
@click.option("--mask-scale", type=float, default=1.3, show_default=True, help="With --run: mask scale.")
@click.option("--seed", type=int, default=0, show_default=True, help="With --run: seed for synthesized faces.")
@click.option("--reid-threshold", type=float, default=0.6, show_default=True,
              help="Distance below which two faces are the same person (dlib's 0.6).")
@click.option("--region-scale", type=float, default=1.6, show_default=True,
              help="Compare mode: face regions are the original face boxes grown by this (squared).")
@click.option("--every", type=int, default=1, show_default=True, help="Evaluate every N-th frame.")
@click.option("--max-frames", type=int, default=None, help="Stop after this many frames per file.")
@click.option("--hog-upsample", type=int, default=1, show_default=True,
              help="dlib HOG detector upsampling (1 finds faces down to ~40 px; 0 is 4x faster).")
@click.option("--hog-min-margin", type=float, default=0.3, show_default=True,
              help="A face only dlib's HOG finds in the original counts if its SVM margin is at least this.")
@click.option("--vo/--no-vo", default=True, show_default=True, help="Monocular visual odometry on videos.")
@click.option("--vo-stride", type=int, default=3, show_default=True, help="Frames between VO steps.")
@click.option("--focal", type=float, default=None, help="VO focal length in px (default: longer frame side).")
@click.option("--crf", type=int, default=18, show_default=True,
              help="x264 crf of the anonymized videos (codec reference; and -o with --run).")
@click.option("--codec-reference", type=click.Choice(("auto", "on", "off")), default="auto", show_default=True,
              help="Re-encode the original like the anonymized file to tell edits from codec noise.")
@click.option("--noise-tolerance", type=float, default=0.0, show_default=True,
              help="Pixel difference still counted as codec noise (added to the reference's).")
@click.option("--require-identity", is_flag=True, help="Fail if dlib (the eval extra) is not installed.")
@click.option("--fail-on-leak", is_flag=True, help="Exit with status 1 when any leak is found.")
@click.option("-q", "--quiet", is_flag=True, help="No progress bars or summary.")
@user_errors
def eval_cmd(paths, run_input, report_dir, output, overwrite, mode, device, threshold, mask_scale, seed, reid_threshold,
             region_scale, every, max_frames, hog_upsample, hog_min_margin, vo, vo_stride, focal, crf, codec_reference,
             noise_tolerance, require_identity, fail_on_leak, quiet):
    """Measure how well faces were anonymized and how much else was kept.

    \b
    faceanon eval clip.mp4 clip_anonymized.mp4       compare two files
    faceanon eval photos/ photos_anonymized/         two folders, matched by relative path
    faceanon eval --run clip.mp4 --mode blur         anonymize, then evaluate

    Identity: dlib ResNet descriptors, Euclidean distance (same person < 0.6); with one folder per
    person, the same-person / different-people criterion of the paper's Table 1 too.
    """
    from faceanon import evaluation as E
    from faceanon.evaluation import identity, report

    if run_input and len(paths) != 1:
        raise ConfigError(f"--run takes one INPUT (file or folder), got {len(paths)}")
    if not run_input and len(paths) != 2:
        raise ConfigError(f"expected ORIGINAL ANONYMIZED (two files or two folders), got {len(paths)} path(s); "
                          "or --run INPUT")
    if output is not None and not run_input:
        raise ConfigError("-o/--output only applies with --run")
    for name, v in (("--every", every), ("--vo-stride", vo_stride)):
        if v < 1:
            raise ConfigError(f"{name} must be at least 1, got {v}")
    if max_frames is not None and max_frames < 1:
        raise ConfigError(f"--max-frames must be at least 1, got {max_frames}")
    if not 0 < reid_threshold:
        raise ConfigError(f"--reid-threshold must be positive, got {reid_threshold}")
    if region_scale < 1.0:
        raise ConfigError(f"--region-scale must be at least 1.0, got {region_scale}")
    if hog_upsample < 0:
        raise ConfigError(f"--hog-upsample must be 0 or more, got {hog_upsample}")

    options = E.EvalOptions(reid_threshold=reid_threshold, region_scale=region_scale, every=every,
                            max_frames=max_frames, hog_upsample=hog_upsample,
                            hog_alone_min_margin=hog_min_margin, vo=vo, vo_stride=vo_stride,
                            focal=focal, crf=crf, codec_reference=codec_reference, noise_tolerance=noise_tolerance)
    bags = None
    if not run_input:
        from faceanon.media import rosbag

        if rosbag.is_bag(paths[0]) or rosbag.is_bag(paths[1]):
            bags, paths = _export_bags(paths, quiet)
            options = replace(options, codec_reference="off")  # the exported topics are lossless
    pairs = E.list_inputs(paths[0]) if run_input else E.match_inputs(paths[0], paths[1])
    report_path = Path(report_dir)
    _check_report_dir(report_path, [Path(p) for p in paths])
    _clear_old_pngs(report_path)

    recognizer = None
    if identity.dlib_available():
        recognizer = identity.load_recognizer()
    elif require_identity:
        raise ConfigError(f"--require-identity: {identity.INSTALL_HINT}")
    elif not quiet:
        click.echo(f"faceanon: warning: identity and leaks not measured; {identity.INSTALL_HINT}", err=True)

    bars = _Bars(quiet)
    meta = {"command": _command_line()}
    try:
        if run_input:
            evaluators, mode_used = _run(pairs, paths[0], output, overwrite, options, recognizer, report_path, bars,
                                         mode=mode, device=device, threshold=threshold, mask_scale=mask_scale,
                                         seed=seed)
            meta.update(mode=mode_used, evaluated_on="the pipeline's frames in memory, before encoding (lossless)")
        else:
            from faceanon.config import DetectionConfig
            from faceanon.detection import load_detector

            detector = load_detector(DetectionConfig(threshold=threshold))
            evaluators = E.evaluate_pairs(pairs, detector=detector, recognizer=recognizer, options=options,
                                          out_dir=report_path, progress=bars)
            meta.update(evaluated_on="the decoded files")
    finally:
        bars.close()
    rep = E.build_report(evaluators, options, meta=meta)
    json_path, md_path = report.write_report(rep, report_path)
    if not quiet:
        for line in _summary_lines(rep, json_path, md_path):
            click.echo(line)
    if fail_on_leak and rep["summary"]["leaks"]:
        click.echo(f"faceanon: error: {rep['summary']['leaks']} leak(s) found (see {md_path})", err=True)
        sys.exit(1)


def _export_bags(paths, quiet: bool):
    """Two ROS bags -> two temporary folders with one lossless video per image topic both bags
    have (so every image topic is evaluated like a clip). Returns (the TemporaryDirectory, paths)."""
    import tempfile

    from faceanon.errors import InputError
    from faceanon.media import rosbag

    if not (rosbag.is_bag(paths[0]) and rosbag.is_bag(paths[1])):
        raise ConfigError("eval compares a ROS bag only with another ROS bag")
    original, anonymized = rosbag.image_topics(paths[0]), rosbag.image_topics(paths[1])
    common = sorted(set(original) & set(anonymized))
    if not common:
        raise InputError(f"{paths[0]} and {paths[1]} have no image topic in common")
    missing = sorted(set(original) - set(anonymized))
    if missing and not quiet:
        click.echo(f"faceanon: warning: image topics not in {paths[1]} (not evaluated): {', '.join(missing)}",
                   err=True)
    tmp = tempfile.TemporaryDirectory(prefix="faceanon-eval-bags-")
    folders = (str(Path(tmp.name) / "original"), str(Path(tmp.name) / "anonymized"))
    for bag, folder in zip(paths, folders):
        rosbag.export_topics(bag, folder, common)
    return tmp, folders


def _run(pairs, input_path, output, overwrite, options, recognizer, report_path, bars, *, mode, device,
         threshold, mask_scale, seed):
    from faceanon import evaluation as E
    from faceanon import media
    from faceanon.pipeline import load_anonymizer

    many = media.classify(input_path) == "dir"
    targets: dict[str, Path] = {}
    if output is not None:
        # All outputs are checked before anything runs: no half-done folder for a bad -o.
        for pair in pairs:
            target = media.mirrored_output(pair.original, input_path, output) if many else Path(output)
            media.check_output(target, [p.original for p in pairs], make_dirs=many)
            if target.exists() and not overwrite:
                raise OutputError(f"{target} already exists (use --overwrite to replace it)")
            targets[pair.name] = target

    def output_for(pair):
        return targets.get(pair.name)

    video_anon = load_anonymizer(mode, device=device, threshold=threshold, mask_scale=mask_scale, seed=seed)
    image_anon = None
    evaluators = []
    for pair in pairs:
        anon = video_anon
        if media.classify(pair.original) == "image":
            # Images are independent: no tracker holding faces over from another file.
            if image_anon is None:
                image_anon = load_anonymizer(video_anon.mode, device=device, threshold=threshold,
                                             mask_scale=mask_scale, seed=seed, tracking=False)
            anon = image_anon
        evaluators += E.evaluate_run([pair], anon, recognizer=recognizer, options=options, out_dir=report_path,
                                     output_for=output_for, progress=bars)
    return evaluators, video_anon.mode
