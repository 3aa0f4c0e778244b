"""Evaluate anonymized media against the originals, frame by frame, as the paper's §IV measures it.

Two entry points (both stream: no video is held in memory):

* :func:`evaluate_pairs` -- ORIGINAL and ANONYMIZED files already on disk (matched by
  :func:`~faceanon.evaluation.pairing.match_inputs`). The face regions are found again on the
  original (pipeline detector + dlib HOG) and grown by ``region_scale``; a lossy output is
  compared also against a decode + re-encode of the original (``codec reference``) to separate
  edits from codec noise.
* :func:`evaluate_run` -- anonymize the input with an :class:`~faceanon.pipeline.Anonymizer` and
  evaluate the frames it returns (lossless, before any encoding); the face regions are the exact
  mattes the pipeline pasted, and per-stage timings give the speed.

Each frame is measured by :func:`~faceanon.evaluation.frame_measure.measure`; an :class:`ItemEvaluator`
keeps one file's measurements, writes its crops, and runs monocular VO on both videos.
:func:`~faceanon.evaluation.report.build_report` turns the evaluators into the report.
"""

from __future__ import annotations

import contextlib
import tempfile
import time
from collections import deque
from collections.abc import Callable
from pathlib import Path

import numpy as np

from faceanon import geometry
from faceanon.errors import InputError
from faceanon.evaluation import identity, perception, plots
from faceanon.evaluation.frame_measure import EvalOptions, Face, FrameMeasure, measure
from faceanon.evaluation.pairing import Pair, slug
from faceanon.evaluation.report import save_png, speed_summary

LOSSLESS_EXTS = frozenset({".png", ".bmp", ".tif", ".tiff", ".ppm", ".pnm", ".pgm", ".pbm", ".y4m", ".exr"})


class ItemEvaluator:
    """Accumulates the measurements of one original/anonymized pair, frame by frame.

    ``detector``: the pipeline's detector (``detect(frame) -> Detections``) or None;
    ``recognizer``: a :class:`~faceanon.evaluation.identity.FaceRecognizer` or None (identity and
    leaks are then reported as not measured). ``out_dir``: where crops are written.
    """

    def __init__(self, pair: Pair, *, detector, recognizer, options: EvalOptions, out_dir: Path,
                 n_frames: int | None = None):
        self.pair, self.detector, self.rec, self.opt = pair, detector, recognizer, options
        self.out_dir = out_dir
        self.slug = slug(pair.name)
        self.measures: list[FrameMeasure] = []
        self.leaks = []
        self.crops: list[dict] = []
        self.label_embeddings: list[np.ndarray] = []
        self.n = 0
        self.orb = perception.make_orb(options.orb_features)
        self.vo_o: perception.VisualOdometry | None = None
        self.vo_a: perception.VisualOdometry | None = None
        # Crops are taken on evenly spaced evaluated frames: about crops_per_item of them per file.
        n_eval = -(-(n_frames or 30 * options.crops_per_item) // max(1, options.every))
        self.crop_every = max(1, -(-n_eval // max(1, options.crops_per_item)))
        self.timings: dict[str, float] = {}
        self.regions_total = 0
        self.process_seconds = 0.0
        self.mode: str | None = None

    @property
    def distances(self) -> list[float]:
        """dlib distance original <-> anonymized of every measured face."""
        return [d for m in self.measures for d in m.distances]

    def add(self, original: np.ndarray, anonymized: np.ndarray, result=None,
            reference: np.ndarray | None = None) -> None:
        """Measure frame ``self.n``. ``result``: the pipeline's FrameResult (``--run``), giving the
        exact mattes and timings; ``reference``: the codec-reference frame (compare mode)."""
        k = self.n
        self.n += 1
        if original.shape != anonymized.shape:
            raise InputError(f"{self.pair.name}: frame {k} is {original.shape[1]}x{original.shape[0]} in the "
                             f"original but {anonymized.shape[1]}x{anonymized.shape[0]} in the anonymized")
        if result is not None:
            for stage, sec in getattr(result, "timings", {}).items():
                self.timings[stage] = self.timings.get(stage, 0.0) + float(sec)
            self.regions_total += len(getattr(result, "regions", ()))
        if self.opt.vo and self.vo_o is None:
            K = perception.intrinsics(original.shape[1], original.shape[0], self.opt.focal)
            self.vo_o = perception.VisualOdometry(K, self.opt.vo_stride, self.orb)
            self.vo_a = perception.VisualOdometry(K, self.opt.vo_stride, self.orb)
        evaluate_now = k % max(1, self.opt.every) == 0
        need_vo = self.opt.vo and k % self.vo_o.stride == 0
        fo = fa = None
        if evaluate_now or need_vo:
            fo = perception.orb_features(original, self.orb)
            fa = perception.orb_features(anonymized, self.orb)
        if self.opt.vo:
            # add() counts every frame but computes features only on its stride, given here.
            self.vo_o.add(features=fo)
            self.vo_a.add(features=fa)
        if evaluate_now:
            m = measure(k, original, anonymized, detector=self.detector, recognizer=self.rec, options=self.opt,
                        item=self.pair.name, result=result, reference=reference, features=(fo, fa))
            self._keep(m, original, anonymized)

    def _keep(self, m: FrameMeasure, original, anonymized) -> None:
        """Record ``m``; write its leaks' crops and, on every ``crop_every``-th measured frame, its faces'."""
        if m.embeddings is not None:
            largest = int(np.argmax(geometry.area(np.array([f.box for f in m.faces], np.float32))))
            self.label_embeddings.append(m.embeddings[largest])
        for lk in m.leaks or ():
            img = plots.side_by_side([plots.crop_with_margin(original, m.faces[lk.face].extent),
                                      plots.crop_with_margin(anonymized, lk.box)],
                                     ["original", "anonymized"], caption=f"LEAK frame {m.frame} d={lk.distance:.3f}")
            lk.crop = self._png("leaks", m.frame, lk.face, img)
            self.leaks.append(lk)
        if len(self.measures) % self.crop_every == 0:
            for i, face in enumerate(m.faces):
                if len(self.crops) < self.opt.crops_per_item * 4:
                    self._save_crop(m, i, face, original, anonymized)
        self.measures.append(m)

    def _png(self, folder: str, k: int, i: int, img: np.ndarray) -> str:
        rel = Path(folder) / f"{self.slug}_f{k:06d}_{i}.png"
        save_png(self.out_dir / rel, img)
        return rel.as_posix()

    def _save_crop(self, m: FrameMeasure, i: int, face: Face, original, anonymized) -> None:
        d = m.distances[i] if m.distances else None
        caption = f"frame {m.frame}" + ("" if d is None else f"  d={d:.3f}")
        img = plots.side_by_side([plots.crop_with_margin(original, face.extent),
                                  plots.crop_with_margin(anonymized, face.extent)],
                                 ["original", "anonymized"], caption=caption)
        self.crops.append({"frame": m.frame, "face": i, "distance": d, "png": self._png("crops", m.frame, i, img)})

    def summary(self) -> dict:
        """This file's part of the report (JSON-ready)."""
        opt, ms = self.opt, self.measures
        orb = {}
        for region in ("inside", "outside", "outside_far") if ms else ():
            rs = [m.orb[region] for m in ms]
            n, matched = sum(r["keypoints_original"] for r in rs), sum(r["matched"] for r in rs)
            hamming = sum((r["mean_hamming"] or 0.0) * r["matched"] for r in rs)
            orb[region] = {"keypoints_original": n, "keypoints_anonymized": sum(r["keypoints_anonymized"] for r in rs),
                           "matched": matched, "matched_fraction": matched / n if n else None,
                           "mean_hamming": hamming / matched if matched else None}
        px = [m.background for m in ms]
        pixels = sum(p["pixels"] for p in px)
        bg = None
        if pixels:
            changed = sum(int(round(p["changed_fraction"] * p["pixels"])) for p in px)
            beyond = sum(p["beyond_noise_fraction"] * p["pixels"] for p in px) / pixels
            ref_beyond = sum(p.get("reference_beyond_noise_fraction", 0.0) * p["pixels"] for p in px) / pixels
            tols = [p["tolerance"] for p in px]
            psnr = [p["psnr"] for p in px if p["psnr"] is not None]
            ref_psnr = [p["reference_psnr"] for p in px if p.get("reference_psnr") is not None]
            has_ref = bool(ref_psnr) or any(t > opt.noise_tolerance for t in tols)
            if changed == 0:
                verdict = "identical"
            elif beyond <= max(2.0 * ref_beyond, 1e-4) and (has_ref or opt.noise_tolerance > 0):
                verdict = "within codec noise"
            else:
                verdict = "changed"
            bg = {"pixels": pixels, "changed_fraction": changed / pixels,
                  "max_abs_diff": max(0, *(p["max_abs_diff"] for p in px)), "beyond_noise_fraction": beyond,
                  "reference_beyond_noise_fraction": ref_beyond if has_ref else None,
                  "tolerance_mean": float(np.mean(tols)) if tols else 0.0,
                  "psnr_mean": float(np.mean(psnr)) if psnr else None,
                  "reference_psnr_mean": float(np.mean(ref_psnr)) if ref_psnr else None,
                  "verdict": verdict}
        vo = None
        if opt.vo and self.vo_o is not None and len(self.vo_o.trajectory.steps) >= 2:
            vo = perception.compare_trajectories(self.vo_o.trajectory, self.vo_a.trajectory)
            vo["positions_original"] = np.round(self.vo_o.trajectory.positions(), 4).tolist()
            vo["positions_anonymized"] = np.round(self.vo_a.trajectory.positions(), 4).tolist()
        dists = self.distances
        out = {
            "name": self.pair.name,
            "original": str(self.pair.original),
            "anonymized": None if self.pair.anonymized is None else str(self.pair.anonymized),
            "label": self.pair.label,
            "mode": self.mode,
            "frames": self.n,
            "frames_evaluated": len(ms),
            "faces": sum(len(m.faces) for m in ms),
            "identity": {
                "measured": self.rec is not None,
                "original_vs_anonymized": identity.summarize(dists),
                "reid_rate": identity.reid_rate(dists, opt.reid_threshold),
            },
            "leaks": len(self.leaks) if self.rec is not None else None,
            "orb": orb,
            "background": bg,
            "vo": vo,
            "crops": self.crops,
            "per_frame": [m.record() for m in ms],
        }
        if self.timings or self.process_seconds:
            out["speed"] = {**speed_summary(self.n, self.process_seconds, self.regions_total, self.timings),
                            "stage_seconds": dict(self.timings)}
        return out


# ------------------------------------------------------------------------------- the two runs


ProgressFn = Callable[[str, int, int | None], None]


def _is_lossy(path: Path) -> bool:
    return path.suffix.lower() not in LOSSLESS_EXTS


def _codec_reference(pair: Pair, opt: EvalOptions, tmp: Path) -> Path | None:
    """The original encoded like the anonymized file (same extension, crf) into ``tmp``."""
    from faceanon.media import open_sink, open_source

    want = opt.codec_reference == "on" or (opt.codec_reference == "auto" and _is_lossy(pair.anonymized))
    if not want:
        return None
    target = tmp / ("reference" + pair.anonymized.suffix.lower())
    with open_source(pair.original) as src:
        with open_sink(target, src.info, crf=opt.crf) as sink:
            for i, frame in enumerate(src):
                if opt.max_frames is not None and i >= opt.max_frames:
                    break
                sink.write(frame)
    return target


def evaluate_pairs(pairs: list[Pair], *, detector, recognizer, options: EvalOptions, out_dir: Path,
                   progress: ProgressFn | None = None) -> list[ItemEvaluator]:
    """Evaluate each pair of files (see module doc); returns one finished evaluator per pair
    (``.summary()``; ``report.build_report`` turns them into the report)."""
    from faceanon.media import open_source

    items = []
    for pair in pairs:
        with tempfile.TemporaryDirectory(prefix="faceanon-eval-") as tmp, contextlib.ExitStack() as stack:
            ref_path = _codec_reference(pair, options, Path(tmp))
            so = stack.enter_context(open_source(pair.original))
            sa = stack.enter_context(open_source(pair.anonymized))
            no, na = so.info.n_frames, sa.info.n_frames
            if no is not None and na is not None and no != na:
                raise InputError(f"{pair.name}: the original has {no} frames but the anonymized "
                                 f"{pair.anonymized} has {na}")
            if (so.info.width, so.info.height) != (sa.info.width, sa.info.height):
                raise InputError(f"{pair.name}: the original is {so.info.width}x{so.info.height} but the "
                                 f"anonymized is {sa.info.width}x{sa.info.height}")
            total = _limit(no, options)
            ev = ItemEvaluator(pair, detector=detector, recognizer=recognizer, options=options, out_dir=out_dir,
                               n_frames=total)
            it_o, it_a = iter(so), iter(sa)
            it_r = iter(stack.enter_context(open_source(ref_path))) if ref_path is not None else None
            while options.max_frames is None or ev.n < options.max_frames:
                fo, fa = next(it_o, None), next(it_a, None)
                if fo is None and fa is None:
                    break
                if fo is None or fa is None:
                    longer, shorter = ("anonymized", "original") if fo is None else ("original", "anonymized")
                    raise InputError(f"{pair.name}: the {shorter} ends after {ev.n} frames but the "
                                     f"{longer} has more")
                ev.add(fo, fa, reference=next(it_r, None) if it_r is not None else None)
                if progress:
                    progress(pair.name, ev.n, total)
            items.append(ev)
    return items


def _limit(n: int | None, opt: EvalOptions) -> int | None:
    if opt.max_frames is None:
        return n
    return opt.max_frames if n is None else min(n, opt.max_frames)


def evaluate_run(pairs: list[Pair], anonymizer, *, recognizer, options: EvalOptions, out_dir: Path,
                 output_for: Callable[[Pair], Path | None] | None = None,
                 progress: ProgressFn | None = None) -> list[ItemEvaluator]:
    """Anonymize each input with ``anonymizer`` and evaluate the returned frames (lossless).

    The leak check's pipeline detector is the anonymizer's own (``anonymizer.detector``).
    ``output_for(pair)``: where to also write the anonymized file (None = not written).
    """
    from faceanon.media import open_sink, open_source

    items = []
    for pair in pairs:
        with open_source(pair.original) as src:
            n_total = _limit(src.info.n_frames, options)
            ev = ItemEvaluator(pair, detector=anonymizer.detector, recognizer=recognizer, options=options,
                               out_dir=out_dir, n_frames=n_total)
            target = output_for(pair) if output_for else None
            sink = open_sink(target, src.info, audio_from=None, crf=options.crf) if target else None
            try:
                _anonymize_and_add(src, anonymizer, sink, ev, options, progress, pair.name, n_total)
                if sink is not None:
                    sink.close()
                    pair.anonymized = sink.path
            except BaseException:
                if sink is not None:
                    sink.abort()
                raise
            ev.mode = getattr(anonymizer, "mode", None)
            items.append(ev)
    return items


def _anonymize_and_add(src, anonymizer, sink, ev: ItemEvaluator, options: EvalOptions,
                       progress: ProgressFn | None, name: str, n_total: int | None) -> None:
    """Anonymize ``src``'s frames through :func:`faceanon.pipeline.run` (what the CLI does, so frames
    between detected ones, ``detect_every``, are measured too), writing them to ``sink`` (or not)
    and adding each (original, anonymized) pair to ``ev``; ``ev.process_seconds`` is the run's time
    without the evaluation's."""
    from faceanon import pipeline

    originals: deque = deque()  # frames read and not yet evaluated (run reads ahead)
    evaluating = 0.0

    def frames():
        for k, frame in enumerate(src):
            if options.max_frames is not None and k >= options.max_frames:
                return
            originals.append(frame)
            yield frame

    def evaluate(res) -> None:
        nonlocal evaluating
        t = time.perf_counter()
        ev.add(originals.popleft(), res.frame, result=res)
        if progress:
            progress(name, ev.n, n_total)
        evaluating += time.perf_counter() - t

    class Written:
        def write(self, frame) -> None:
            if sink is not None:
                sink.write(frame)

    t = time.perf_counter()
    pipeline.run(frames(), anonymizer, Written(), evaluate)
    ev.process_seconds += time.perf_counter() - t - evaluating
