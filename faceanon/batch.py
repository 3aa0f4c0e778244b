"""Many clips at once: completion records (resume), the run summary, and the schedulers that run
one clip per worker process (``--jobs N``) or per Ray task (``--ray``).

This module knows nothing about anonymizing: the caller passes a picklable ``setup(arg)`` (run once
per worker process, e.g. load the anonymizer) and ``work(job, tick) -> ClipResult`` (one clip;
``tick(n)`` reports n more frames done). Library code: it raises and reports through callbacks,
it never prints.

Completion records. When an output is complete (renamed to its final name) the worker writes a
hidden sidecar ``.NAME.faceanon.json`` beside it, atomically (temp + rename): the input's size and
mtime, the output's size and mtime and the settings that made it. A later run skips an output only
if its record exists and all of these still match; anything else (no record, a record from other
settings, an input or output changed since) is redone. A crash between the output's rename and the
record's leaves an output without a record: it is redone, never trusted.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Protocol

from faceanon.device import available_cores
from faceanon.errors import ConfigError, FaceanonError, OutputError

RECORD_FORMAT = "faceanon-output/1"
SUMMARY_NAME = "faceanon-summary.jsonl"


class JobLike(Protocol):
    source: str
    target: str
    label: str


@dataclass
class ClipResult:
    """What happened to one input. ``status``: done | skipped (already complete) | failed | interrupted."""

    input: str
    output: str
    status: str = "done"
    frames: int = 0
    faces: int = 0
    held: int = 0
    fallbacks: int = 0
    fps: float = 0.0
    seconds: float = 0.0
    warnings: list[str] = field(default_factory=list)
    error: str | None = None
    exit_code: int = 0

    def as_record(self) -> dict:
        rec = asdict(self)
        rec.pop("exit_code")
        rec["fps"] = round(self.fps, 3)
        rec["seconds"] = round(self.seconds, 3)
        return rec


# ---------------------------------------------------------------------------------------------------
# completion records


def record_path(target: str | os.PathLike) -> Path:
    """The hidden sidecar beside ``target`` that says it is complete."""
    t = Path(target)
    return t.with_name(f".{t.name}.faceanon.json")


def _stat(path: str | os.PathLike) -> dict | None:
    """Size and mtime of a file; of a folder (a ROS 2 bag), the total size and latest mtime of the
    files in it."""
    try:
        st = os.stat(path)
        if not os.path.isdir(path):
            return {"size": st.st_size, "mtime_ns": st.st_mtime_ns}
        files = [os.stat(os.path.join(d, n)) for d, _, names in os.walk(path) for n in names]
    except OSError:
        return None
    return {"size": sum(f.st_size for f in files), "mtime_ns": max([f.st_mtime_ns for f in files], default=0),
            "files": len(files)}


def write_record(job: JobLike, settings: dict, result: ClipResult) -> None:
    """Record that ``job.target`` is complete (call after the output's final rename)."""
    out = _stat(job.target)
    if out is None:
        raise OutputError(f"output {job.target}: missing after it was written")
    rec = {"format": RECORD_FORMAT, "input": os.path.abspath(job.source), "input_stat": _stat(job.source),
           "output_stat": out, "settings": settings,
           "result": {k: v for k, v in result.as_record().items() if k not in ("input", "output", "status")}}
    _write_atomically(record_path(job.target), json.dumps(rec, sort_keys=True),
                      f"output {job.target}: cannot write its completion record")


def _write_atomically(path: Path, text: str, what: str) -> None:
    """``text`` into ``path`` through a hidden temporary file, fsynced and renamed; OutputError
    (``what`` and the reason, one line) when it cannot be written. No temporary file is left,
    whatever stops the write (an OS error, or Ctrl-C / a stop signal in the middle of it)."""
    tmp = path.with_name(f".{path.name}.partial")
    try:
        with open(tmp, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except OSError as e:
        raise OutputError(f"{what} ({e.strerror or e})") from None
    finally:
        tmp.unlink(missing_ok=True)  # gone already after the rename


def completed(job: JobLike, settings: dict) -> ClipResult | None:
    """The recorded result if ``job.target`` is complete for this input and these settings, else None."""
    try:
        rec = json.loads(record_path(job.target).read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(rec, dict) or rec.get("format") != RECORD_FORMAT:
        return None
    if rec.get("settings") != json.loads(json.dumps(settings, sort_keys=True)):
        return None
    if rec.get("input_stat") != _stat(job.source) or rec.get("output_stat") != _stat(job.target):
        return None
    r = rec.get("result") or {}
    return ClipResult(job.source, job.target, "skipped", frames=int(r.get("frames", 0)), faces=int(r.get("faces", 0)),
                      held=int(r.get("held", 0)), fallbacks=int(r.get("fallbacks", 0)),
                      fps=float(r.get("fps", 0.0)), seconds=0.0, warnings=list(r.get("warnings", [])))


@dataclass
class Plan:
    todo: list = field(default_factory=list)  # jobs to run, in order
    skipped: list[ClipResult] = field(default_factory=list)
    redo: int = 0  # outputs that existed but were not complete for these settings


def plan_resume(jobs: Sequence[JobLike], settings: dict, overwrite: bool) -> Plan:
    """Split ``jobs`` into those to run and those whose outputs are already complete."""
    plan = Plan()
    for job in jobs:
        done = None if overwrite else completed(job, settings)
        if done is not None:
            plan.skipped.append(done)
            continue
        if not overwrite and os.path.lexists(job.target):
            plan.redo += 1
        plan.todo.append(job)
    return plan


def write_summary(path: str | os.PathLike, results: Sequence[ClipResult]) -> Path:
    """``results`` as JSON lines (one record per clip), written atomically."""
    p = Path(path)
    _write_atomically(p, "".join(json.dumps(r.as_record()) + "\n" for r in results), f"summary {p}: cannot write it")
    return p


# ---------------------------------------------------------------------------------------------------
# how many workers, how many threads each


def split_cores(jobs: int | None, n_clips: int, threads: int | None = None,
                cores: int | None = None) -> tuple[int, int]:
    """(workers, threads per worker): ``jobs`` None = one per core; never more workers than clips;
    threads default to cores // workers so that workers x threads <= cores."""
    cores = cores or available_cores()
    if jobs is not None and jobs < 1:
        raise ConfigError(f"--jobs must be at least 1, got {jobs}")
    if threads is not None and threads < 1:
        raise ConfigError(f"--threads must be at least 1, got {threads}")
    workers = max(1, min(jobs or cores, max(1, n_clips)))
    return workers, threads or max(1, cores // workers)


def set_threads(threads: int | None) -> None:
    """Limit this process's compute threads (torch, OpenCV; onnxruntime takes them at session build)."""
    if not threads:
        return
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ[var] = str(threads)
    import cv2

    cv2.setNumThreads(threads)
    if "torch" in sys.modules or _importable("torch"):
        import torch

        torch.set_num_threads(threads)


def _importable(name: str) -> bool:
    import importlib.util

    return importlib.util.find_spec(name) is not None


# ---------------------------------------------------------------------------------------------------
# running


Setup = Callable[[Any], None]
Work = Callable[[Any, Callable[[int], None]], ClipResult]
OnEvent = Callable[[str, Any], None]
"""``on_event(kind, payload)``: ("frames", n) more frames done; ("result", ClipResult) a clip ended."""


def _failed(job: JobLike, exc: BaseException) -> ClipResult:
    if isinstance(exc, FaceanonError):
        msg, code = " ".join(str(exc).split()), exc.exit_code
    else:
        msg, code = f"internal error: {type(exc).__name__}: {' '.join(str(exc).split())}", 1
    return ClipResult(job.source, job.target, "failed", error=msg, exit_code=code)


def safe_work(work: Work, job: JobLike, tick: Callable[[int], None]) -> ClipResult:
    """``work(job, tick)``; any error becomes a failed result (one clip never stops the others)."""
    try:
        return work(job, tick)
    except Exception as e:  # noqa: BLE001 - reported per clip, never swallowed silently
        return _failed(job, e)


def run_inline(jobs: Sequence[JobLike], work: Work, on_event: OnEvent) -> list[ClipResult]:
    """One clip after another in this process (``--jobs 1``)."""
    results = []
    for job in jobs:
        r = safe_work(work, job, lambda n: on_event("frames", n))
        results.append(r)
        on_event("result", r)
    return results


class WorkerInitError(FaceanonError):
    """A worker could not start (its setup raised); carries the original message and exit code."""


def run_processes(jobs: Sequence[JobLike], workers: int, setup: Setup, setup_arg: Any, work: Work,
                  on_event: OnEvent) -> list[ClipResult]:
    """Clips in ``workers`` spawned processes, each running ``setup(setup_arg)`` once.

    Each worker has its own pipe and is handed one clip at a time, so it is always known which
    clip a worker holds: a worker that dies (killed, out of memory) fails that clip only and is
    replaced. A setup error in a worker is raised here (as the original FaceanonError when it is
    one). Ctrl-C: every worker gets SIGTERM, which aborts the clip it is writing (its partial file
    removed), then KeyboardInterrupt propagates.
    """
    import collections
    import multiprocessing as mp
    from multiprocessing.connection import wait

    ctx = mp.get_context("spawn")
    pending = collections.deque(range(len(jobs)))
    results: dict[int, ClipResult] = {}
    procs: dict[int, tuple[Any, Any]] = {}  # wid -> (process, our end of its pipe)
    busy: dict[int, int] = {}  # wid -> index of the clip it holds
    next_wid = 0

    def start() -> None:
        nonlocal next_wid
        ours, theirs = ctx.Pipe()
        p = ctx.Process(target=_worker_main, args=(theirs, setup, setup_arg, work, os.getpid()),
                        daemon=True, name=f"faceanon-worker-{next_wid}")
        p.start()
        theirs.close()
        procs[next_wid] = (p, ours)
        next_wid += 1

    def hand_out(wid: int) -> None:
        conn = procs[wid][1]
        if pending:
            idx = pending.popleft()
            busy[wid] = idx
            conn.send((idx, jobs[idx]))
        else:
            conn.send(None)

    def died(wid: int) -> None:
        p, conn = procs.pop(wid)
        p.join(timeout=5)
        conn.close()
        idx = busy.pop(wid, None)
        if idx is None and p.exitcode not in (0, None):
            raise WorkerInitError(f"a worker process died while starting (exit code {p.exitcode})")
        if idx is not None and idx not in results:
            job = jobs[idx]
            code = p.exitcode
            why = f"signal {-code}" if code is not None and code < 0 else f"exit code {code}"
            r = ClipResult(job.source, job.target, "failed",
                           error=f"{job.label}: the worker process died ({why}) while anonymizing it", exit_code=1)
            results[idx] = r
            on_event("result", r)
        if pending and len(procs) < workers:
            start()

    try:
        for _ in range(min(workers, len(jobs))):
            start()
        while len(results) < len(jobs):
            if not procs:
                start()
            by_conn = {conn: wid for wid, (_, conn) in procs.items()}
            by_sentinel = {p.sentinel: wid for wid, (p, _) in procs.items()}
            ready = wait([*by_conn, *by_sentinel], timeout=1.0)
            dead = set()
            for obj in ready:
                if obj in by_conn:
                    wid = by_conn[obj]
                    try:
                        while obj.poll():
                            msg = obj.recv()
                            _handle(msg, wid, results, busy, on_event, hand_out)
                    except (EOFError, OSError):
                        dead.add(wid)
                else:
                    dead.add(by_sentinel[obj])
            for wid in dead:
                if wid in procs:
                    conn = procs[wid][1]
                    try:  # what it sent before dying still counts
                        while conn.poll():
                            _handle(conn.recv(), wid, results, busy, on_event, lambda w: None)
                    except (EOFError, OSError):
                        pass
                    died(wid)
        for _, conn in procs.values():
            try:
                conn.send(None)
            except OSError:
                pass
        for p, _ in procs.values():
            p.join(timeout=30)
    except BaseException:
        _stop([p for p, _ in procs.values()])
        raise
    finally:
        for p, conn in procs.values():
            if p.is_alive():
                p.kill()
                p.join(timeout=5)
            conn.close()
    return [results[i] for i in range(len(jobs))]


def _handle(msg, wid: int, results: dict, busy: dict, on_event: OnEvent, hand_out) -> None:
    kind = msg[0]
    if kind == "ready":
        hand_out(wid)
    elif kind == "frames":
        on_event("frames", msg[1])
    elif kind == "result":
        idx, r = msg[1], msg[2]
        busy.pop(wid, None)
        if idx not in results:
            results[idx] = r
            on_event("result", r)
        hand_out(wid)
    elif kind == "init_error":
        err = msg[1]
        raise err if isinstance(err, FaceanonError) else WorkerInitError(str(err))


def _stop(procs) -> None:
    """SIGTERM each live worker (aborts its clip cleanly), wait, then kill what is left."""
    procs = [p for p in procs if p.is_alive()]
    for p in procs:
        try:
            os.kill(p.pid, signal.SIGTERM)
        except OSError:
            pass
    deadline = time.monotonic() + 30
    for p in procs:
        p.join(timeout=max(0.1, deadline - time.monotonic()))
        if p.is_alive():
            p.kill()
            p.join(timeout=5)


_BUSY = False


def _on_term(signum, frame) -> None:
    if _BUSY:
        raise KeyboardInterrupt  # unwinds the clip: its sink aborts, the partial file is removed
    os._exit(128 + signum)


def _watch_parent(parent: int) -> None:
    while True:
        time.sleep(0.5)
        if os.getppid() != parent:  # the main process is gone: stop like on SIGTERM
            os.kill(os.getpid(), signal.SIGTERM)
            return


def _worker_main(conn, setup: Setup, setup_arg, work: Work, parent: int) -> None:
    global _BUSY
    # The terminal's Ctrl-C goes to the whole process group: the main process decides and tells
    # workers with SIGTERM, so a worker never dies half-way on its own.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _on_term)
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True).start()
    try:
        setup(setup_arg)
    except BaseException as e:  # noqa: BLE001 - sent to the main process, which raises it
        conn.send(("init_error", e if isinstance(e, FaceanonError) else WorkerInitError(f"{type(e).__name__}: {e}")))
        return
    pending = [0]
    last = [time.monotonic()]

    def tick(n: int) -> None:
        pending[0] += n
        now = time.monotonic()
        if now - last[0] > 0.5:
            conn.send(("frames", pending[0]))
            pending[0] = 0
            last[0] = now

    conn.send(("ready",))
    while True:
        try:
            item = conn.recv()
        except EOFError:
            return
        if item is None:
            return
        idx, job = item
        _BUSY = True
        try:
            r = safe_work(work, job, tick)
        except KeyboardInterrupt:
            conn.send(("result", idx, ClipResult(job.source, job.target, "interrupted", error="interrupted")))
            return
        finally:
            _BUSY = False
        if pending[0]:
            conn.send(("frames", pending[0]))
            pending[0] = 0
        conn.send(("result", idx, r))


# ---------------------------------------------------------------------------------------------------
# Ray


_RAY_READY: dict[str, bool] = {}


def _ray_clip(setup: Setup, setup_arg, work: Work, job) -> ClipResult:
    """One Ray task: set this worker process up once per distinct ``setup_arg``, then do one clip."""
    key = json.dumps(setup_arg, sort_keys=True, default=str)
    if not _RAY_READY.get(key):
        setup(setup_arg)
        _RAY_READY.clear()
        _RAY_READY[key] = True
    return safe_work(work, job, lambda n: None)


def ray_connect(address: str):
    """Import ray and connect: ``local`` starts a Ray instance on this machine, ``auto`` joins the
    cluster this node belongs to (``ray start``), anything else is a cluster address
    (``ray://head:10001`` or ``head:6379``). An already initialised Ray (e.g. by a test) is used as is."""
    try:
        import ray
    except ImportError:
        raise ConfigError("--ray needs the ray extra: pip install 'faceanon[ray]'") from None
    if ray.is_initialized():
        return ray
    try:
        if address == "local":
            ray.init(include_dashboard=False, log_to_driver=False, configure_logging=False)
        else:
            ray.init(address=address, log_to_driver=False, configure_logging=False)
    except (ConnectionError, RuntimeError, ValueError) as e:
        hint = " (start one with `ray start --head`, or use --ray local)" if address == "auto" else ""
        why = " ".join(str(e).split())[:200]
        raise ConfigError(f"--ray {address}: cannot connect to a Ray cluster{hint}: {why}") from None
    return ray


def run_ray(jobs: Sequence[JobLike], address: str, setup: Setup, setup_arg, work: Work, on_event: OnEvent, *,
            num_cpus: float = 1, num_gpus: float = 0, max_retries: int = 1) -> list[ClipResult]:
    """One Ray task per clip, each asking for ``num_cpus`` CPUs and ``num_gpus`` GPUs. Inputs and
    outputs must be paths every node sees (shared storage). Ctrl-C cancels the tasks (a running
    clip gets KeyboardInterrupt, which aborts its partial file)."""
    ray = ray_connect(address)
    remote = ray.remote(_ray_clip).options(num_cpus=num_cpus, num_gpus=num_gpus, max_retries=max_retries)
    refs = {remote.remote(setup, setup_arg, work, job): i for i, job in enumerate(jobs)}
    results: dict[int, ClipResult] = {}
    pending = list(refs)
    try:
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            for ref in ready:
                i = refs[ref]
                try:
                    r = ray.get(ref)
                except Exception as e:  # noqa: BLE001 - a task that crashed or a node that was lost
                    r = ClipResult(jobs[i].source, jobs[i].target, "failed",
                                   error=f"Ray task failed: {' '.join(str(e).split())[:300]}", exit_code=1)
                results[i] = r
                on_event("result", r)
    except BaseException:
        for ref in pending:
            try:
                ray.cancel(ref)
            except Exception:  # noqa: BLE001
                pass
        raise
    return [results[i] for i in range(len(jobs))]
