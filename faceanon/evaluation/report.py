"""The evaluation report: :func:`build_report` (the JSON-ready dict from finished evaluators) and
:func:`write_report`: ``report.json`` (everything, machine-readable) and ``report.md``
(for people: the paper's Table 1 in form, leaks with crops, perception, speed, per-file plots).

The PNGs the Markdown links to live beside it: ``crops/`` and ``leaks/`` (written while
evaluating) and ``plots/`` (written here).
"""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

import cv2
import numpy as np

from faceanon.errors import OutputError
from faceanon.evaluation import identity, plots
from faceanon.evaluation.frame_measure import DEFINITIONS
from faceanon.evaluation.pairing import slug


def _f(v, digits: int = 3, pct: bool = False) -> str:
    if v is None:
        return "–"
    if pct:
        return f"{100 * v:.{max(0, digits - 2)}f} %"
    if isinstance(v, int | np.integer):
        return str(int(v))
    return f"{v:.{digits}f}"


def save_png(path: Path, rgb: np.ndarray) -> None:
    """Write an RGB image as PNG, creating its folder; OutputError when it cannot be written."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        raise OutputError(f"cannot write {path}")


def build_report(evaluators: list, options, *, meta: dict | None = None,
                 criterion_per_item: int = 5) -> dict:
    """The whole report (JSON-ready dict) from finished evaluators.

    ``identity`` is the paper's Table 1 in form: ``criterion`` (mean distance same person /
    different people, from the data when the inputs are one folder per person: up to
    ``criterion_per_item`` evenly spaced largest-face embeddings per file), ``original_vs_anonymized``
    over every original face, per identity group, and the re-identification rate.
    """
    items = [ev.summary() for ev in evaluators]
    measured = any(ev.rec is not None for ev in evaluators)
    dists = [d for ev in evaluators for d in ev.distances]
    labels, embs = [], []
    for ev in evaluators:
        e = ev.label_embeddings
        if ev.pair.label is None or not e:
            continue
        idx = np.unique(np.linspace(0, len(e) - 1, min(criterion_per_item, len(e))).round().astype(int))
        for i in idx:
            labels.append(ev.pair.label)
            embs.append(e[i])
    if len(embs) >= 2:
        crit = identity.criterion(np.asarray(embs), labels)
        crit["identities"] = sorted(set(labels))
        crit["faces"] = len(embs)
    else:
        crit = {"same_person": identity.summarize([]), "different_people": identity.summarize([]),
                "identities": None, "faces": len(embs),
                "note": "identities unknown: put the originals in one folder per person"}
    groups: dict[str, list[float]] = {}
    for ev in evaluators:
        groups.setdefault(ev.pair.label or "(all)", []).extend(ev.distances)
    ident = {
        "measured": measured,
        "criterion": crit,
        "original_vs_anonymized": identity.summarize(dists),
        "per_group": {g: identity.summarize(v) for g, v in sorted(groups.items())},
        "reid_rate": identity.reid_rate(dists, options.reid_threshold),
        "reid_threshold": options.reid_threshold,
    }
    leaks = [asdict(lk) for ev in evaluators for lk in ev.leaks]
    orb: dict = {}
    for it in items:
        for region, r in it["orb"].items():
            acc = orb.setdefault(region, {"keypoints_original": 0, "keypoints_anonymized": 0, "matched": 0})
            for key in acc:
                acc[key] += r[key]
    for acc in orb.values():
        n = acc["keypoints_original"]
        acc["matched_fraction"] = acc["matched"] / n if n else None
    bgs = [it["background"] for it in items if it["background"]]
    background = None
    if bgs:
        pix = sum(b["pixels"] for b in bgs)
        verdicts = {b["verdict"] for b in bgs}
        background = {
            "pixels": pix,
            "changed_fraction": sum(b["changed_fraction"] * b["pixels"] for b in bgs) / pix,
            "beyond_noise_fraction": sum(b["beyond_noise_fraction"] * b["pixels"] for b in bgs) / pix,
            "max_abs_diff": max(b["max_abs_diff"] for b in bgs),
            "verdict": "changed" if "changed" in verdicts else
                       ("within codec noise" if "within codec noise" in verdicts else "identical"),
            "items_changed": [it["name"] for it in items
                              if it["background"] and it["background"]["verdict"] == "changed"],
        }
    vos = [it["vo"] for it in items if it["vo"] and it["vo"]["compared"]]
    vo = None
    if vos:
        def mean_of(key, stat):
            v = [x[key][stat] for x in vos if x[key][stat] is not None]
            return float(np.mean(v)) if v else None

        vo = {"videos": len(vos), "steps_compared": sum(x["compared"] for x in vos),
              "rotation_error_deg_mean": mean_of("rotation_error_deg", "mean"),
              "rotation_error_deg_max": max((x["rotation_error_deg"]["max"] or 0.0) for x in vos),
              "translation_error_deg_mean": mean_of("translation_error_deg", "mean"),
              "translation_error_deg_median": mean_of("translation_error_deg", "median"),
              "steps_degenerate": sum(x.get("degenerate", 0) for x in vos),
              "lost_original": sum(x["lost_original"] for x in vos),
              "lost_anonymized": sum(x["lost_anonymized"] for x in vos)}
    speeds = [it["speed"] for it in items if it.get("speed")]
    speed = None
    if speeds:
        stage: dict[str, float] = {}
        for s in speeds:
            for k, v in s["stage_seconds"].items():
                stage[k] = stage.get(k, 0.0) + v
        speed = speed_summary(sum(s["frames"] for s in speeds), sum(s["seconds"] for s in speeds),
                              sum(s["regions"] for s in speeds), stage)
    return {
        "format": "faceanon.eval/1",
        **(meta or {}),
        "options": asdict(options),
        "definitions": DEFINITIONS,
        "summary": {
            "items": len(items),
            "frames": sum(it["frames"] for it in items),
            "frames_evaluated": sum(it["frames_evaluated"] for it in items),
            "faces": sum(it["faces"] for it in items),
            "leaks": len(leaks) if measured else None,
            "reid_rate": ident["reid_rate"],
            "mean_distance": ident["original_vs_anonymized"]["mean"],
            "orb_outside_matched": (orb.get("outside") or {}).get("matched_fraction"),
            "orb_inside_matched": (orb.get("inside") or {}).get("matched_fraction"),
            "orb_outside_far_matched": (orb.get("outside_far") or {}).get("matched_fraction"),
            "background": None if background is None else background["verdict"],
        },
        "identity": ident,
        "leaks": leaks,
        "orb": orb,
        "background": background,
        "vo": vo,
        "speed": speed,
        "items": items,
    }


def speed_summary(frames: int, seconds: float, regions: int, stage_seconds: dict[str, float]) -> dict:
    """fps, ms per frame (total and per stage) and ms per face of the replace stage."""
    n = max(frames, 1)
    return {"frames": frames, "seconds": seconds, "fps": frames / seconds if seconds > 0 else None,
            "ms_per_frame": {"total": 1000.0 * seconds / n, **{k: 1000.0 * v / n for k, v in stage_seconds.items()}},
            "regions": regions,
            "replace_ms_per_face": 1000.0 * stage_seconds.get("replace", 0.0) / regions if regions else None}


def item_plots(item: dict, out_dir: Path, slug: str) -> dict[str, str]:
    """Per-frame plots of one item (faces found / anonymized / leaks; ORB matched; VO top view);
    returns {kind: relative png path}."""
    frames = item["per_frame"]
    out: dict[str, str] = {}
    if len(frames) < 2:
        return out
    x = np.array([f["frame"] for f in frames], np.float64)
    series = [("faces in original", [f["faces"] for f in frames])]
    if any("regions" in f for f in frames):
        series.append(("regions anonymized", [f.get("regions", np.nan) for f in frames]))
    else:
        series.append(("faces changed", [f["changed"] for f in frames]))
    for name in sorted({k for f in frames for k in f["output_faces"]}):
        label = "dlib HOG" if name == "dlib_hog" else name
        series.append((f"faces in output ({label})", [f["output_faces"].get(name, np.nan) for f in frames]))
    if any("leaks" in f for f in frames):
        series.append(("leaks", [f.get("leaks", np.nan) for f in frames]))
    img = plots.line_plot([(a, np.asarray(b, np.float64)) for a, b in series], x=x,
                          title=f"{item['name']}: faces per frame", ylabel="count")
    rel = f"plots/{slug}_faces.png"
    save_png(out_dir / rel, img)
    out["faces"] = rel
    orb = [("ORB matched inside faces", [np.nan if f["orb"]["inside"] is None else f["orb"]["inside"]
                                         for f in frames]),
           ("ORB matched outside", [np.nan if f["orb"]["outside"] is None else f["orb"]["outside"] for f in frames])]
    img = plots.line_plot([(a, np.asarray(b, np.float64)) for a, b in orb], x=x, step=False,
                          title=f"{item['name']}: share of original ORB keypoints matched", ylabel="share")
    rel = f"plots/{slug}_orb.png"
    save_png(out_dir / rel, img)
    out["orb"] = rel
    vo = item.get("vo")
    if vo and vo.get("positions_original"):
        img = plots.trajectory_plot([("original", np.asarray(vo["positions_original"])),
                                     ("anonymized", np.asarray(vo["positions_anonymized"]))],
                                    title="monocular VO, top view (unit steps)")
        rel = f"plots/{slug}_vo.png"
        save_png(out_dir / rel, img)
        out["vo"] = rel
    return out


def markdown(report: dict, plot_paths: dict[str, dict[str, str]]) -> str:
    """The report for people, as Markdown (links relative to the report folder)."""
    s = report["summary"]
    ident = report["identity"]
    L: list[str] = ["# faceanon evaluation", ""]
    if report.get("command"):
        L += [f"`{report['command']}`", ""]
    mode = report.get("mode")
    L += [f"- inputs: {s['items']} file(s), {s['frames']} frame(s), {s['frames_evaluated']} evaluated, "
          f"{s['faces']} original face(s)" + (f"; mode **{mode}**" if mode else "")]
    if report.get("evaluated_on"):
        L.append(f"- evaluated on: {report['evaluated_on']}")
    if s["leaks"] is None:
        L.append("- **leaks: NOT CHECKED** (dlib is not installed: `pip install 'faceanon[eval]'`)")
    else:
        L.append(f"- **leaks: {s['leaks']}**" + (" (goal: 0)" if s["leaks"] else " ✓"))
    L.append(f"- re-identified at d < {ident['reid_threshold']}: {_f(s['reid_rate'], 3, pct=True)}; "
             f"mean distance original ↔ anonymized {_f(s['mean_distance'])}")
    L.append(f"- ORB keypoints still matched: outside faces {_f(s['orb_outside_matched'], 3, pct=True)} "
             f"(beyond the descriptor patch's reach {_f(s.get('orb_outside_far_matched'), 3, pct=True)}), "
             f"inside {_f(s['orb_inside_matched'], 3, pct=True)}")
    if s["background"]:
        L.append(f"- pixels outside the face regions: **{s['background']}**")
    L.append("")

    L += ["## Identity (paper Table 1 in form)", ""]
    if not ident["measured"]:
        L += ["Not measured: dlib is not installed (`pip install 'faceanon[eval]'`).", ""]
    else:
        c = ident["criterion"]
        L += ["| | same person | different people | original ↔ anonymized | re-identified (d < "
              f"{ident['reid_threshold']}) |", "|---|---|---|---|---|"]
        L.append(f"| mean distance | {_f(c['same_person']['mean'])} (n={c['same_person']['n']}) | "
                 f"{_f(c['different_people']['mean'])} (n={c['different_people']['n']}) | "
                 f"{_f(ident['original_vs_anonymized']['mean'])} (n={ident['original_vs_anonymized']['n']}) | "
                 f"{_f(ident['reid_rate'], 3, pct=True)} |")
        L.append("")
        if c.get("note"):
            L += [f"Criterion columns: {c['note']}.", ""]
        if len(ident["per_group"]) > 1:
            L += ["| group | faces | mean d | min d |", "|---|---|---|---|"]
            for g, v in ident["per_group"].items():
                L.append(f"| {g} | {v['n']} | {_f(v['mean'])} | {_f(v['min'])} |")
            L.append("")
        L += [f"Distance: {report['definitions']['distance']}.", ""]

    L += ["## Leaks", "", report["definitions"]["leak"] + ".", ""]
    if report["leaks"]:
        L += ["| file | frame | detectors | distance | crop |", "|---|---|---|---|---|"]
        for lk in report["leaks"]:
            L.append(f"| {lk['item']} | {lk['frame']} | {', '.join(lk['detectors'])} | {lk['distance']:.3f} | "
                     f"![leak]({lk['crop']}) |")
        L.append("")
    elif s["leaks"] is not None:
        L += ["None found.", ""]

    L += ["## Perception preserved (ORB-SLAM2 features)", ""]
    orb = report["orb"]
    if orb:
        L += ["| region | keypoints original | keypoints anonymized | matched | share matched |",
              "|---|---|---|---|---|"]
        for region in ("outside", "outside_far", "inside"):
            r = orb.get(region)
            label = {"outside": "outside faces", "outside_far": "outside, beyond patch reach",
                     "inside": "inside faces"}[region]
            if r:
                L.append(f"| {label} | {r['keypoints_original']} | {r['keypoints_anonymized']} | "
                         f"{r['matched']} | {_f(r['matched_fraction'], 3, pct=True)} |")
        L += ["", f"Matched: {report['definitions']['orb_matched']}.", ""]
    bg = report["background"]
    if bg:
        L += ["| pixels outside face regions | value |", "|---|---|",
              f"| changed at all (exact) | {_f(bg['changed_fraction'], 5, pct=True)} |",
              f"| largest abs difference | {bg['max_abs_diff']} |",
              f"| changed beyond codec noise | {_f(bg['beyond_noise_fraction'], 5, pct=True)} |",
              f"| verdict | **{bg['verdict']}** |"]
        if bg["items_changed"]:
            L.append(f"| files changed | {', '.join(bg['items_changed'][:20])} |")
        L += ["", f"Regions: {report['definitions']['face_regions']}. Noise: "
              f"{report['definitions']['background_beyond_noise']}.", ""]
    vo = report["vo"]
    if vo:
        L += ["| visual odometry (original vs anonymized) | value |", "|---|---|",
              f"| videos / steps compared | {vo['videos']} / {vo['steps_compared']} |",
              f"| rotation error, mean / max (deg) | {_f(vo['rotation_error_deg_mean'])} / "
              f"{_f(vo['rotation_error_deg_max'])} |",
              f"| translation direction error, mean / median (deg) | {_f(vo['translation_error_deg_mean'], 2)} / "
              f"{_f(vo['translation_error_deg_median'], 2)} |",
              f"| steps degenerate (planar / rotation only) | {vo.get('steps_degenerate', 0)} |",
              f"| steps lost original / anonymized | {vo['lost_original']} / {vo['lost_anonymized']} |",
              "", f"VO: {report['definitions']['vo']}.", ""]

    sp = report["speed"]
    if sp:
        L += ["## Speed", "", "| measure | value |", "|---|---|",
              f"| frames | {sp['frames']} |", f"| end-to-end fps (anonymizer only) | {_f(sp['fps'], 2)} |"]
        for k, v in sp["ms_per_frame"].items():
            L.append(f"| ms per frame: {k} | {_f(v, 1)} |")
        L.append(f"| ms per face, replace stage ({mode or 'mode'}) | {_f(sp['replace_ms_per_face'], 2)} |")
        L.append("")

    L += ["## Files", "", "| file | frames | faces | mean d | re-id | leaks | ORB outside | background |",
          "|---|---|---|---|---|---|---|---|"]
    for it in report["items"]:
        idn = it["identity"]
        bgv = it["background"]["verdict"] if it["background"] else "–"
        out = (it["orb"].get("outside") or {}).get("matched_fraction")
        L.append(f"| {it['name']} | {it['frames']} | {it['faces']} | {_f(idn['original_vs_anonymized']['mean'])} | "
                 f"{_f(idn['reid_rate'], 3, pct=True)} | {_f(it['leaks'])} | {_f(out, 3, pct=True)} | {bgv} |")
    L.append("")
    for it in report["items"]:
        pp = plot_paths.get(it["name"], {})
        if not pp and not it["crops"]:
            continue
        L += [f"### {it['name']}", ""]
        for kind in ("faces", "orb", "vo"):
            if kind in pp:
                L += [f"![{kind}]({pp[kind]})", ""]
        if it["crops"]:
            L += [" ".join(f"![frame {c['frame']}]({c['png']})" for c in it["crops"]), ""]
    return "\n".join(L) + "\n"


def _jsonable(o):
    if isinstance(o, dict):
        return {str(k): _jsonable(v) for k, v in o.items()}
    if isinstance(o, list | tuple):
        return [_jsonable(v) for v in o]
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return None if not np.isfinite(o) else float(o)
    if isinstance(o, float) and not np.isfinite(o):
        return None
    if isinstance(o, np.ndarray):
        return _jsonable(o.tolist())
    if isinstance(o, Path):
        return str(o)
    return o


def write_report(report: dict, out_dir: Path) -> tuple[Path, Path]:
    """Write ``report.json`` and ``report.md`` (+ plots) into ``out_dir``; returns both paths."""
    out_dir = Path(out_dir)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise OutputError(f"cannot create report folder {out_dir}: {e.strerror}") from None
    plot_paths = {it["name"]: item_plots(it, out_dir, slug(it["name"])) for it in report["items"]}
    jpath, mpath = out_dir / "report.json", out_dir / "report.md"
    try:
        jpath.write_text(json.dumps(_jsonable(report), indent=1) + "\n")
        mpath.write_text(markdown(report, plot_paths))
    except OSError as e:
        raise OutputError(f"cannot write the report into {out_dir}: {e.strerror}") from None
    return jpath, mpath
