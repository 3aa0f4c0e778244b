"""Folder runs at dataset size: parallel clips, resume after an interruption, the summary, one
failing clip never stopping the others (faceanon.batch and `faceanon DIR -o OUT --jobs N`)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from test_cli import FACEANON, face_frames, run_cli, write_clip

from faceanon import batch, media
from faceanon.batch import ClipResult

FF_CLIPS = ["original_sequences/youtube/c23/videos/000.mp4", "original_sequences/youtube/c23/videos/001.mp4",
            "manipulated_sequences/Deepfakes/c23/videos/000_001.mp4",
            "manipulated_sequences/Face2Face/c23/videos/001_000.mp4"]


def ff_tree(root: Path, n_frames: int = 6, bad: bool = True) -> Path:
    """A small tree in the FaceForensics++ layout, real face clips plus (optionally) one broken file."""
    frames = (face_frames(min(n_frames, 16)) * 8)[:n_frames]  # face_frames pans at most ~20 frames
    for rel in FF_CLIPS:
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        write_clip(root / rel, frames)
    if bad:
        (root / "manipulated_sequences/Face2Face/c23/videos/broken.mp4").write_bytes(b"not a video at all")
    return root


def summary(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / batch.SUMMARY_NAME).read_text().splitlines()]


# ---------------------------------------------------------------------------------------------------
# the library: scheduling with stand-in work functions (no models: fast)


class FakeJob:
    def __init__(self, source, target, label):
        self.source, self.target, self.label, self.kind = source, target, label, "video"


def fake_setup(arg) -> None:
    os.environ["FAKE_SETUP"] = str(arg)


def fake_work(job, tick) -> ClipResult:
    if job.label == "crash":
        os._exit(9)  # a worker that dies (like an out-of-memory kill)
    if job.label == "error":
        raise ValueError("boom")
    tick(3)
    Path(job.target).write_text(os.environ["FAKE_SETUP"])
    return ClipResult(job.source, job.target, frames=3, faces=1)


def test_processes_isolate_failures_and_crashes(tmp_path):
    labels = ["a", "crash", "b", "error", "c"]
    jobs = [FakeJob(str(tmp_path / f"{x}.in"), str(tmp_path / f"{x}.out"), x) for x in labels]
    events = []
    results = batch.run_processes(jobs, 2, fake_setup, "ready", fake_work, lambda k, p: events.append((k, p)))
    status = {r.output: r.status for r in results}
    assert [status[j.target] for j in jobs] == ["done", "failed", "done", "failed", "done"]
    assert "worker process died" in results[1].error and "boom" in results[3].error
    assert all((tmp_path / f"{x}.out").read_text() == "ready" for x in "abc")
    assert sum(p for k, p in events if k == "frames") == 9
    assert sum(k == "result" for k, _ in events) == 5


def test_a_clip_of_a_folder_run_ticks_the_overall_bar_once_per_frame(tmp_path):
    from faceanon.cli import batch as cli_batch
    from faceanon.cli.anonymize import plan_jobs

    clip = tmp_path / "clip.mp4"
    write_clip(clip, face_frames(7))
    (job,) = plan_jobs((str(clip),), str(tmp_path / "out.mp4"), False)
    opts = {"size": None, "fps": None, "input_format": None, "no_audio": True, "crf": 18, "codec": "libx264",
            "output_format": None, "strict": False, "keep_metadata": False, "topics": None, "overwrite": False}
    cli_batch.setup({"load": {"mode": "blur", "device": "cpu"}, "opts": opts, "settings": {}, "threads": 2})
    ticks = []
    result = cli_batch.process_clip(job, ticks.append)
    assert result.status == "done" and result.frames == 7
    assert sum(ticks) == 7


def test_split_cores_never_oversubscribes():
    assert batch.split_cores(None, 10, cores=8) == (8, 1)
    assert batch.split_cores(2, 10, cores=8) == (2, 4)
    assert batch.split_cores(4, 2, cores=8) == (2, 4)  # never more workers than clips
    assert batch.split_cores(3, 10, cores=2) == (3, 1)
    for workers, threads in (batch.split_cores(j, 50, cores=c) for j in (None, 1, 2, 3) for c in (1, 2, 16)):
        assert workers * threads <= max(16, workers)
    with pytest.raises(Exception, match="--jobs"):
        batch.split_cores(0, 3)


def test_completion_record_checks_input_output_and_settings(tmp_path):
    src, dst = tmp_path / "a.mp4", tmp_path / "out.mp4"
    src.write_bytes(b"input")
    dst.write_bytes(b"output")
    job = FakeJob(str(src), str(dst), "a")
    assert batch.completed(job, {"mode": "blur"}) is None  # no record: not trusted
    batch.write_record(job, {"mode": "blur"}, ClipResult(str(src), str(dst), frames=7))
    assert batch.completed(job, {"mode": "blur"}).frames == 7
    assert batch.completed(job, {"mode": "synth"}) is None  # other settings
    dst.write_bytes(b"outpu")  # truncated since
    assert batch.completed(job, {"mode": "blur"}) is None
    plan = batch.plan_resume([job], {"mode": "blur"}, overwrite=False)
    assert len(plan.todo) == 1 and plan.redo == 1


# ---------------------------------------------------------------------------------------------------
# the command


def test_a_record_write_stopped_midway_leaves_no_temporary_file(tmp_path, monkeypatch):
    target = tmp_path / ".clip.mp4.faceanon.json"

    def interrupted(fd):
        raise KeyboardInterrupt  # Ctrl-C (or a stop signal) while the record is being synced

    monkeypatch.setattr(batch.os, "fsync", interrupted)
    with pytest.raises(KeyboardInterrupt):
        batch._write_atomically(target, "{}", "record")
    assert list(tmp_path.iterdir()) == []
    monkeypatch.undo()
    batch._write_atomically(target, "{}", "record")
    assert [p.name for p in tmp_path.iterdir()] == [target.name] and target.read_text() == "{}"


def test_folder_jobs_2_mirrors_faceforensics_layout_summary_and_exit_code(tmp_path):
    tree = ff_tree(tmp_path / "FaceForensics")
    out = tmp_path / "anon"
    proc = run_cli(tree, "-o", out, "--mode", "blur", "--jobs", "2")
    err = proc.stderr.decode()
    assert proc.returncode == 2, err  # one clip failed: the exit code says so
    assert "Traceback" not in err and "broken.mp4" in err
    for rel in FF_CLIPS:
        p = media.probe(out / rel)
        assert p.n_frames == 6, rel
    rows = {Path(r["input"]).name: r for r in summary(out)}
    assert len(rows) == 5
    assert rows["broken.mp4"]["status"] == "failed" and rows["broken.mp4"]["error"]
    for name in ("000.mp4", "001.mp4", "000_001.mp4", "001_000.mp4"):
        r = rows[name]
        assert r["status"] == "done" and r["frames"] == 6 and r["faces"] >= 5 and r["error"] is None, r
        assert set(r) >= {"input", "output", "frames", "faces", "fallbacks", "fps", "warnings", "error"}
    assert not list(out.rglob(".*partial*"))


def _complete(out: Path) -> dict[str, int]:
    """Outputs that have a completion record -> their mtime_ns."""
    found = {}
    for rec in out.rglob(".*.faceanon.json"):
        target = rec.with_name(rec.name[1:-len(".faceanon.json")])
        found[str(target.relative_to(out))] = target.stat().st_mtime_ns
    return found


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_interrupted_folder_run_resumes_and_redoes_nothing_complete(tmp_path, jobs):
    tree = ff_tree(tmp_path / "in", n_frames=40, bad=False)
    out = tmp_path / "out"
    proc = subprocess.Popen([*FACEANON, str(tree), "-o", str(out), "--mode", "blur", "--jobs", jobs],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 180
    # Interrupt once at least one output is complete and another one is being written.
    while time.time() < deadline:
        if out.exists() and _complete(out) and list(out.rglob(".*partial*")):
            break
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=90)
    assert proc.returncode == 130, err.decode()
    assert "Traceback" not in err.decode()
    assert not list(out.rglob(".*partial*")), "a half-written file was left"
    before = _complete(out)
    assert 1 <= len(before) < len(FF_CLIPS)
    # (An output renamed but not yet recorded when the signal came would be redone, never trusted.)
    assert set(before) <= {str(p.relative_to(out)) for p in out.rglob("*.mp4")}

    proc = run_cli(tree, "-o", out, "--mode", "blur", "--jobs", jobs)
    err = proc.stderr.decode()
    assert proc.returncode == 0, err
    assert f"{len(before)} of {len(FF_CLIPS)} outputs are already complete, skipped" in err
    after = _complete(out)
    assert set(after) == set(FF_CLIPS)
    assert all(after[k] == v for k, v in before.items()), "a complete output was redone"
    rows = {r["output"]: r["status"] for r in summary(out)}
    assert sorted(rows.values()).count("skipped") == len(before)
    for rel in FF_CLIPS:
        assert media.probe(out / rel).n_frames == 40


def test_rerun_redoes_changed_and_overwrite_redoes_all(tmp_path):
    tree = ff_tree(tmp_path / "in", n_frames=4, bad=False)
    out = tmp_path / "out"
    assert run_cli(tree, "-o", out, "--mode", "blur", "--jobs", "1", "-q").returncode == 0
    first = _complete(out)
    # Damage one output: its record no longer matches, so only it is redone.
    victim = out / FF_CLIPS[0]
    victim.write_bytes(victim.read_bytes()[:100])
    proc = run_cli(tree, "-o", out, "--mode", "blur", "--jobs", "1")
    err = proc.stderr.decode()
    assert proc.returncode == 0, err
    assert "3 of 4 outputs are already complete" in err and "1 existing output" in err
    assert media.probe(victim).n_frames == 4
    second = _complete(out)
    assert all(second[k] == first[k] for k in FF_CLIPS[1:])
    # Other settings: nothing matches any more.
    proc = run_cli(tree, "-o", out, "--mode", "mosaic", "--jobs", "1")
    assert "outputs are already complete" not in proc.stderr.decode() and proc.returncode == 0
    third = _complete(out)
    proc = run_cli(tree, "-o", out, "--mode", "mosaic", "--jobs", "1", "--overwrite")
    assert proc.returncode == 0 and "outputs are already complete" not in proc.stderr.decode()
    assert all(_complete(out)[k] != third[k] for k in FF_CLIPS)
    assert {r["status"] for r in summary(out)} == {"done"}


def _frames(path: Path):
    with media.open_source(path) as src:
        return list(src)


def test_ray_outputs_identical_to_jobs_1(tmp_path):
    ray = pytest.importorskip("ray")
    from click.testing import CliRunner

    from faceanon.cli import main

    tree = ff_tree(tmp_path / "in", n_frames=4)
    ref, out = tmp_path / "jobs1", tmp_path / "ray"
    common = ["--mode", "blur", "--seed", "3", "--threads", "1", "-q"]
    assert run_cli(tree, "-o", ref, "--jobs", "1", *common).returncode == 2  # broken.mp4 fails
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, configure_logging=False)
    try:
        res = CliRunner().invoke(main, [str(tree), "-o", str(out), "--ray", "auto", *common])
    finally:
        ray.shutdown()
    assert res.exit_code == 2, res.output
    assert "broken.mp4" in res.output and "1 of 5 inputs failed" in res.output
    for rel in FF_CLIPS:
        a, b = _frames(ref / rel), _frames(out / rel)
        assert len(a) == len(b) == 4 and all(np.array_equal(x, y) for x, y in zip(a, b)), rel
    strip = [{k: v for k, v in r.items() if k not in ("output", "fps", "seconds")} for r in summary(out)]
    assert strip == [{k: v for k, v in r.items() if k not in ("output", "fps", "seconds")} for r in summary(ref)]
    assert set(_complete(out)) == set(FF_CLIPS)  # same completion records, so the same resume rule


def test_ray_without_a_cluster_is_one_line(tmp_path):
    pytest.importorskip("ray")
    from test_cli import one_error_line

    tree = ff_tree(tmp_path / "in", n_frames=2, bad=False)
    env = {"RAY_ADDRESS": ""}
    line = one_error_line(run_cli(tree, "-o", tmp_path / "out", "--mode", "blur", "--ray", "auto", env=env))
    assert "ray start --head" in line
    assert not (tmp_path / "out" / batch.SUMMARY_NAME).exists()


def test_single_input_still_refuses_existing_output(tmp_path):
    clip = write_clip(tmp_path / "c.mp4", face_frames(3))
    out = tmp_path / "o.mp4"
    out.write_bytes(b"keep")
    proc = run_cli(clip, "-o", out, "--jobs", "2")
    assert proc.returncode == 3 and out.read_bytes() == b"keep"


if __name__ == "__main__":  # pragma: no cover
    sys.exit(pytest.main([__file__, "-q"]))
