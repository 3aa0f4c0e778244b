"""Algorithm 1's loop: the Trainer (networks, optimizers, sampler, RNG state, checkpoints), the
``train`` function behind ``faceanon train`` and the ``export`` function behind ``faceanon export``.

Run folder layout::

    RUN_DIR/config.json            the TrainConfig + data source + command
    RUN_DIR/losses.jsonl           one line per ``log_every`` steps: step, wall time, mean of each term
    RUN_DIR/samples/step_NNNNNNN.png   grids: rows x_in | G(x) colourized | G^s(G(x)) | y colourized
    RUN_DIR/checkpoints/last.pt    everything needed to continue bit-for-bit (nets, optimizers,
                                   sampler + RNG states, image pools, margins, step)
"""

from __future__ import annotations

import json
import platform
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch

from faceanon import weights
from faceanon.device import resolve_device
from faceanon.errors import ConfigError, InputError, OutputError, WeightsError
from faceanon.models import build, remove_spectral_norm
from faceanon.training import losses as L
from faceanon.training.config import TrainConfig
from faceanon.training.data import PairSampler, PartsDataset, _to_tensors
from faceanon.training.steps import NET_NAMES, ImagePool, Networks, algorithm1_step, make_optimizers
from faceanon.training.vgg import LICENCE as VGG_LICENCE
from faceanon.training.vgg import load_vgg16, tiny_vgg
from faceanon.types import N_PARTS, PART_LABELS, colorize

STATE_FORMAT = "faceanon.trainstate/1"


def hardware(device: str) -> str:
    if device.startswith("cuda"):
        return f"{torch.cuda.get_device_name(torch.device(device))}, torch {torch.__version__}"
    cpu = platform.processor() or platform.machine()
    return f"CPU {cpu} x{torch.get_num_threads()} threads, torch {torch.__version__}"


def _to_uint8(x: torch.Tensor) -> np.ndarray:
    return ((x.detach().float().clamp(-1, 1) + 1) * 127.5).round().byte().permute(0, 2, 3, 1).cpu().numpy()


class Trainer:
    """Everything Algorithm 1 updates, built from a TrainConfig and a dataset.

    Building is seeded: networks from ``torch.manual_seed(cfg.seed)``, the sampler from
    ``cfg.seed + 1``, noise z and the image pools from ``cfg.seed + 2``. ``psi`` defaults to the
    ImageNet VGG16 (``cfg.vgg == "vgg16"``, fetched once into the cache) or a seeded tiny one.
    """

    def __init__(self, cfg: TrainConfig, dataset: PartsDataset, device: str = "cpu",
                 psi: torch.nn.Module | None = None, margins: tuple[float, ...] | None = None) -> None:
        self.cfg, self.dataset, self.device = cfg, dataset, device
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(cfg.seed)
            nets = {name: build(arch, **args) for name, (arch, args) in cfg.arch_args().items()}
            if psi is None:
                torch.manual_seed(cfg.seed + 4)
                psi = load_vgg16() if cfg.vgg == "vgg16" else tiny_vgg()
        self.nets = Networks(**{k: v.to(device).train() for k, v in nets.items()}, psi=psi.to(device).eval())
        self.opts = make_optimizers(self.nets, cfg)
        self.sampler = PairSampler(dataset, cfg.batch_size, cfg.seed + 1, resolutions=cfg.resolutions,
                                   p_lowres=cfg.p_lowres, flip=cfg.flip, photometric=cfg.photometric)
        self.rng = torch.Generator().manual_seed(cfg.seed + 2)
        self.pools = {"x": ImagePool(cfg.pool_size, self.rng), "y": ImagePool(cfg.pool_size, self.rng)}
        self.step = 0
        self.wall = 0.0
        self.history: list[dict] = []  # config changes of continued runs: {"step", "changes"}
        # ε of eq. (13): the config's, the ones given (a resumed run's), or calibrated on the data.
        chosen = cfg.vgg_margins if cfg.vgg_margins is not None else margins
        self.margins: tuple[float, ...] = tuple(chosen) if chosen is not None else self.calibrate_margins()

    @torch.no_grad()
    def calibrate_margins(self, n_pairs: int = 64) -> tuple[float, ...]:
        """ε_i = cfg.vgg_margin_scale × median over random pairs (x, x~ ≠ x) of d_i(x, x~), the
        per-layer VGG distance of eq. (13) between two different training faces: G^s(G(x)) may then
        sit up to that fraction of an inter-identity distance from x before L_VGG pulls it back."""
        n = len(self.dataset)
        gen = torch.Generator().manual_seed(self.cfg.seed + 3)
        a = torch.randint(n, (n_pairs,), generator=gen)
        b = (a + torch.randint(1, n, (n_pairs,), generator=gen)) % n
        dists = []
        for s in range(0, n_pairs, 16):
            xa, _ = _to_tensors([self.dataset.load(int(i)) for i in a[s: s + 16]])
            xb, _ = _to_tensors([self.dataset.load(int(i)) for i in b[s: s + 16]])
            psi = self.nets.psi
            dists.append(L.vgg_distances(psi(xa.to(self.device)), psi(xb.to(self.device))).cpu())
        med = torch.cat(dists).median(0).values
        return tuple(float(v) * self.cfg.vgg_margin_scale for v in med)

    def _noise(self) -> torch.Tensor | None:
        if self.cfg.z_dim == 0:
            return None
        return torch.randn(self.cfg.batch_size, self.cfg.z_dim, generator=self.rng).to(self.device)

    def train_step(self) -> dict[str, float]:
        """Select (x, y, x~) and run one Algorithm-1 iteration; returns the named losses."""
        t0 = time.perf_counter()
        batch = self.sampler.next().to(self.device)
        z_seg, z_syn = self._noise(), self._noise()
        use_gt = None
        if self.cfg.syn_gt_prob > 0:
            use_gt = (torch.rand(self.cfg.batch_size, generator=self.rng) < self.cfg.syn_gt_prob).to(self.device)
        logs = algorithm1_step(self.nets, self.opts, batch, self.cfg, self.margins, self.pools, z_seg, z_syn,
                               use_gt)
        self.step += 1
        self.wall += time.perf_counter() - t0
        return logs

    @torch.no_grad()
    def sample_grid(self, n: int = 4) -> np.ndarray:
        """(4·S, n·S, 3) uint8 picture of the first ``n`` dataset samples: rows x | G(x) | G^s(G(x)) | y."""
        n = min(n, len(self.dataset))
        x, y_idx = _to_tensors([self.dataset.load(i) for i in range(n)])
        x = x.to(self.device)
        self.nets.G.eval()
        self.nets.G_s.eval()
        try:
            labels = self.nets.G(x).argmax(1)
            onehot = torch.nn.functional.one_hot(labels, N_PARTS).permute(0, 3, 1, 2).float()
            z = None if self.cfg.z_dim == 0 else torch.zeros(n, self.cfg.z_dim, device=self.device)
            fake = self.nets.G_s(onehot, z)
        finally:
            self.nets.G.train()
            self.nets.G_s.train()
        rows = [_to_uint8(x), colorize(labels.cpu().numpy()), _to_uint8(fake), colorize(y_idx.numpy())]
        return np.concatenate([np.concatenate(list(r), axis=1) for r in rows], axis=0)

    # ------------------------------------------------------------ state

    def state_dict(self) -> dict[str, Any]:
        return {
            "format": STATE_FORMAT,
            "step": self.step,
            "wall": self.wall,
            "config": self.cfg.to_dict(),
            "arch": {k: [a, args] for k, (a, args) in self.cfg.arch_args().items()},
            "nets": {n: getattr(self.nets, n).state_dict() for n in NET_NAMES},
            "psi": self.nets.psi.state_dict() if self.cfg.vgg == "tiny" else None,
            "opts": {k: getattr(self.opts, k).state_dict() for k in ("seg_G", "seg_D", "syn_G", "syn_D")},
            "sampler": self.sampler.state_dict(),
            "rng": self.rng.get_state(),
            "torch_rng": torch.get_rng_state(),
            "cuda_rng": torch.cuda.get_rng_state_all() if torch.cuda.is_available() else [],
            "pools": {k: p.state_dict() for k, p in self.pools.items()},
            "margins": list(self.margins),
            "config_history": list(self.history),
            "data_source": self.dataset.source,
            "hardware": hardware(self.device),
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        if state.get("format") != STATE_FORMAT:
            raise InputError(f"not a {STATE_FORMAT} training checkpoint")
        for n in NET_NAMES:
            getattr(self.nets, n).load_state_dict(state["nets"][n])
        if state.get("psi") is not None:
            self.nets.psi.load_state_dict(state["psi"])
        for k, s in state["opts"].items():
            getattr(self.opts, k).load_state_dict(s)
        self.sampler.load_state_dict(state["sampler"])
        self.rng.set_state(state["rng"])
        torch.set_rng_state(state["torch_rng"])
        if state["cuda_rng"] and torch.cuda.is_available():
            torch.cuda.set_rng_state_all(state["cuda_rng"])
        for k, p in self.pools.items():
            p.load_state_dict(state["pools"][k], self.device)
        self.margins = tuple(state["margins"])
        self.history = list(state.get("config_history", []))
        self.step, self.wall = int(state["step"]), float(state["wall"])

    def save(self, path: Path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        torch.save(self.state_dict(), tmp)
        tmp.replace(path)
        return path


def load_state(path: Path) -> dict[str, Any]:
    """A training checkpoint (``weights_only=True``: tensors and plain values only)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"training checkpoint {path} is missing")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # truncated / foreign file
        raise InputError(f"{path} cannot be read as a training checkpoint: {type(e).__name__}: {e}") from None
    if not isinstance(state, dict) or state.get("format") != STATE_FORMAT:
        raise InputError(f"{path} is not a {STATE_FORMAT} training checkpoint")
    return state


def _truncate_log(log: Path, step: int) -> None:
    if not log.is_file():
        return
    keep = [ln for ln in log.read_text().splitlines() if ln.strip() and json.loads(ln).get("step", 0) <= step]
    log.write_text("".join(ln + "\n" for ln in keep))


RUNTIME_KEYS = ("steps", "log_every", "image_every", "checkpoint_every")
# Loss weights and data-side choices a continued run may change (each change is recorded with the step
# it took effect in the checkpoint's ``config_history``); everything else fixes the networks' shapes
# or the optimizers' state and must stay.
TUNABLE_KEYS = ("lambda_cyc", "lambda_s", "lambda_dist", "lambda_fm", "lambda_vgg", "lambda_cyc_s", "dist_loss",
                "syn_gt_prob", "cyc_blur", "photometric", "p_lowres", "resolutions", "flip", "vgg_margin_scale")


def train(cfg: TrainConfig, dataset: PartsDataset, out_dir: str | Path, *, device: str = "auto",
          resume: bool = False, command: str = "", psi: torch.nn.Module | None = None,
          on_step: Callable[[int, dict[str, float]], None] | None = None) -> Trainer:
    """Run Algorithm 1 until ``cfg.steps`` iterations are done; returns the Trainer.

    ``resume``: continue from ``out_dir/checkpoints/last.pt`` (its config is used; ``RUNTIME_KEYS``
    and the loss/data settings of ``TUNABLE_KEYS`` may be changed, the latter recorded in
    ``config_history`` with the step they took effect); without it an existing
    checkpoint there is an OutputError (never overwrite a run silently). ``on_step(step, logs)`` is
    called after every iteration (the CLI's progress bar).
    """
    out = Path(out_dir)
    ckpt = out / "checkpoints" / "last.pt"
    device = resolve_device(device)
    state, changes = None, {}
    if resume:
        state = load_state(ckpt)
        old = TrainConfig.from_dict(state["config"])
        before, after = old.to_dict(), cfg.to_dict()
        diff = [k for k in before if k not in RUNTIME_KEYS and before[k] != after[k]]
        fixed = [k for k in diff if k not in TUNABLE_KEYS]
        if fixed:
            raise ConfigError(f"--resume with a config that differs from the run's in {', '.join(fixed)} "
                              f"(only {', '.join(TUNABLE_KEYS)} may change when a run continues)")
        cfg = old.replace(**{k: getattr(cfg, k) for k in (*RUNTIME_KEYS, *diff)})
        changes = {k: [before[k], after[k]] for k in diff}
    elif ckpt.exists():
        raise OutputError(f"{out} already holds a training run; pass --resume to continue it or choose another --out")
    if dataset.size != cfg.size:
        raise ConfigError(f"dataset is read at {dataset.size}px but the config says size {cfg.size}")
    out.mkdir(parents=True, exist_ok=True)
    trainer = Trainer(cfg, dataset, device, psi=psi, margins=None if state is None else tuple(state["margins"]))
    log = out / "losses.jsonl"
    if state is not None:
        trainer.load_state_dict(state)
        _truncate_log(log, trainer.step)
        trainer.history = [h for h in trainer.history if h["step"] < trainer.step]
        if "vgg_margin_scale" in changes and cfg.vgg_margins is None:
            # calibrated margins ε_i = scale × median d_i(x, x~): rescale them with the scale
            old_scale, new_scale = changes["vgg_margin_scale"]
            trainer.margins = tuple(m * new_scale / old_scale for m in trainer.margins)
        if changes:
            trainer.history.append({"step": trainer.step, "changes": changes})
    (out / "config.json").write_text(json.dumps({"config": cfg.to_dict(), "data": str(dataset.root),
                                                 "data_source": dataset.source, "command": command,
                                                 "vgg_margins": list(trainer.margins), "device": device,
                                                 "config_history": trainer.history,
                                                 "hardware": hardware(device)}, indent=2) + "\n")
    sums: dict[str, float] = {}
    count = 0
    with open(log, "a") as logf:
        while trainer.step < cfg.steps:
            logs = trainer.train_step()
            for k, v in logs.items():
                sums[k] = sums.get(k, 0.0) + v
            count += 1
            step = trainer.step
            if step % cfg.log_every == 0 or step == cfg.steps:
                bad = [k for k, v in sums.items() if not np.isfinite(v)]
                line = {"step": step, "wall": round(trainer.wall, 3), **{k: v / count for k, v in sums.items()}}
                logf.write(json.dumps(line) + "\n")
                logf.flush()
                sums, count = {}, 0
                if bad:
                    trainer.save(out / "checkpoints" / "diverged.pt")
                    raise ConfigError(f"training diverged at step {step} (non-finite {', '.join(bad)}); "
                                      "lower the learning rates or change gan modes")
            if step % cfg.image_every == 0 or step == cfg.steps:
                grid = trainer.sample_grid()
                (out / "samples").mkdir(exist_ok=True)
                cv2.imwrite(str(out / "samples" / f"step_{step:07d}.png"), cv2.cvtColor(grid, cv2.COLOR_RGB2BGR))
            if step % cfg.checkpoint_every == 0 or step == cfg.steps:
                trainer.save(ckpt)
            if on_step is not None:
                on_step(step, logs)
    return trainer


# ---------------------------------------------------------------- export

LICENCE_NOTE = ("code MIT (faceanon); weights trained by faceanon on {data}; the training data's own terms "
                "apply to these weights")


def export(run_dir: str | Path, out_dir: str | Path, *, checkpoint: str | Path | None = None, fp16: bool = True,
           command: str = "", register: bool = True) -> list[Path]:
    """Write ``G.pt`` (segmentation) and ``G_s.pt`` (synthesis) from a run's checkpoint into
    ``out_dir`` as self-describing checkpoints (``faceanon.weights.save_checkpoint``) and, with
    ``register``, record them in ``out_dir``'s manifest. G^s is written with its spectral norms
    folded into plain weights (arch_args ``spectral_norm: false``), which computes what the trained
    network computes in eval mode. ``fp16`` stores float16 tensors (the loader casts back)."""
    run_dir = Path(run_dir)
    state = load_state(Path(checkpoint) if checkpoint else run_dir / "checkpoints" / "last.pt")
    cfg = TrainConfig.from_dict(state["config"])
    info = {}
    if (run_dir / "config.json").is_file():
        info = json.loads((run_dir / "config.json").read_text())
    data = state.get("data_source") or info.get("data_source", "unknown data")
    out_dir = Path(out_dir)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise OutputError(f"cannot create {out_dir}: {e.strerror}") from None
    meta = {"input_size": cfg.size, "labels": list(PART_LABELS), "steps": int(state["step"]),
            "config": cfg.to_dict(), "data_source": data, "wall_time_s": round(float(state["wall"]), 1),
            "hardware": state.get("hardware", ""), "train_command": info.get("command", ""),
            "licence": LICENCE_NOTE.format(data=data), "vgg": f"{cfg.vgg} ({VGG_LICENCE})",
            "vgg_margins": list(state["margins"]), "config_history": list(state.get("config_history", []))}
    written = []
    for name, role, file in (("G", "segmentation", "G.pt"), ("G_s", "synthesis", "G_s.pt")):
        arch, args = cfg.arch_args()[name]
        net = build(arch, **args)
        try:
            net.load_state_dict(state["nets"][name])
        except RuntimeError as e:
            raise WeightsError(f"checkpoint's {name} does not fit its config: {str(e).splitlines()[0]}") from None
        if name == "G_s":
            net = remove_spectral_norm(net)
            args = {**args, "spectral_norm": False}
        sd = {k: (v.half() if fp16 and torch.is_floating_point(v) else v) for k, v in net.state_dict().items()}
        extra = {"z_dim": cfg.z_dim} if name == "G_s" else {}
        path = weights.save_checkpoint(out_dir / file, arch, args, sd, **meta, **extra, role=role)
        if register:
            trained = f"trained by `{info.get('command') or 'faceanon train'}` on {data}"
            weights.add_to_manifest(
                path, role=role, licence=LICENCE_NOTE.format(data=data), source=trained,
                provenance=f"{trained}; exported by `{command or 'faceanon export'}`",
                arch=arch, input_size=cfg.size, steps=int(state["step"]), wall_time_s=round(float(state["wall"]), 1),
                hardware=state.get("hardware", ""), dtype="float16" if fp16 else "float32",
            )
        written.append(path)
    return written
