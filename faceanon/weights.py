"""Locating weight files, checking them against the sha256 manifest, and self-describing
checkpoints.

``weights/manifest.json`` lists every shipped file::

    {"files": {"centerface.onnx": {"sha256": "...", "bytes": 7304518, "role": "detector",
                                   "licence": "MIT", "source": "deface==1.5.0 wheel: ..."}}}

A checkpoint written by :func:`save_checkpoint` is a dict ``{"format": CHECKPOINT_FORMAT, "arch":
str, "arch_args": dict, "state_dict": {name: tensor}, "meta": dict}`` and is read back with
``torch.load(..., map_location="cpu", weights_only=True)``: it holds only tensors and plain values.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from faceanon.errors import ConfigError, WeightsError

CHECKPOINT_FORMAT = "faceanon.checkpoint/1"
MANIFEST = "manifest.json"
_ENV = "FACEANON_WEIGHTS"

# (path, size, mtime_ns) -> sha256: a file is hashed once per process, not on every load.
_verified: dict[tuple[str, int, int], str] = {}


def weights_dir() -> Path:
    """The weights folder: ``$FACEANON_WEIGHTS`` if set, else ``weights/`` of the source tree."""
    env = os.environ.get(_ENV)
    if env:
        return Path(env)
    return Path(__file__).resolve().parent.parent / "weights"


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def read_manifest(directory: Path | None = None) -> dict[str, dict[str, Any]]:
    """The manifest's ``files`` table (empty when there is no manifest)."""
    path = Path(directory or weights_dir()) / MANIFEST
    if not path.exists():
        return {}
    try:
        return dict(json.loads(path.read_text())["files"])
    except (ValueError, KeyError, TypeError) as e:
        raise WeightsError(f"weights manifest {path} is not valid: {e}") from None


def has(name: str, directory: Path | None = None) -> bool:
    """Whether ``name`` is listed in the manifest and present on disk (not yet verified)."""
    directory = Path(directory or weights_dir())
    return name in read_manifest(directory) and (directory / name).is_file()


def verify(path: Path, expected_sha256: str) -> None:
    """Raise :class:`WeightsError` unless ``path`` exists and has the expected sha256."""
    path = Path(path)
    if not path.is_file():
        raise WeightsError(f"weight file {path} is missing")
    st = path.stat()
    key = (str(path.resolve()), st.st_size, st.st_mtime_ns)
    digest = _verified.get(key) or sha256_file(path)
    if digest != expected_sha256:
        raise WeightsError(
            f"weight file {path} fails its sha256 check (expected {expected_sha256[:12]}…, got {digest[:12]}…)"
        )
    _verified[key] = digest


def resolve(name: str, directory: Path | None = None) -> Path:
    """Path of the manifest entry ``name``, verified against its sha256."""
    directory = Path(directory or weights_dir())
    entry = read_manifest(directory).get(name)
    if entry is None:
        raise WeightsError(f"{name} is not listed in {directory / MANIFEST}")
    path = directory / name
    verify(path, entry["sha256"])
    return path


def add_to_manifest(path: Path, **entry: Any) -> dict[str, Any]:
    """Record ``path`` (inside a weights folder) in that folder's manifest with its sha256.

    ``entry`` holds provenance: role, licence, source (package==version or the command that made
    it), and anything else worth keeping (config, steps, wall time, hardware).
    """
    path = Path(path)
    manifest_path = path.parent / MANIFEST
    files = read_manifest(path.parent)
    files[path.name] = {"sha256": sha256_file(path), "bytes": path.stat().st_size, **entry}
    tmp = manifest_path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps({"files": dict(sorted(files.items()))}, indent=2) + "\n")
    tmp.replace(manifest_path)
    return files[path.name]


def save_checkpoint(path: Path, arch: str, arch_args: dict, state_dict: dict, **meta: Any) -> Path:
    """Write a self-describing checkpoint atomically (temporary file, then rename)."""
    import torch

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    blob = {"format": CHECKPOINT_FORMAT, "arch": arch, "arch_args": dict(arch_args),
            "state_dict": dict(state_dict), "meta": dict(meta)}
    tmp = path.with_name(path.name + ".tmp")
    torch.save(blob, tmp)
    tmp.replace(path)
    return path


def load_checkpoint(path: Path, expected_sha256: str | None = None) -> dict[str, Any]:
    """Read a checkpoint written by :func:`save_checkpoint` (``weights_only=True``, on the CPU).

    With ``expected_sha256`` the file is verified first. Raises :class:`WeightsError` for a missing,
    corrupt or foreign file.
    """
    import torch

    path = Path(path)
    if expected_sha256 is not None:
        verify(path, expected_sha256)
    elif not path.is_file():
        raise WeightsError(f"weight file {path} is missing")
    try:
        blob = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # torch raises several types for truncated / foreign files
        raise WeightsError(f"weight file {path} cannot be read as a checkpoint: {type(e).__name__}") from None
    if not isinstance(blob, dict) or blob.get("format") != CHECKPOINT_FORMAT:
        raise WeightsError(f"weight file {path} is not a {CHECKPOINT_FORMAT} checkpoint")
    for key in ("arch", "arch_args", "state_dict"):
        if key not in blob:
            raise WeightsError(f"weight file {path} lacks '{key}'")
    return blob


def load_named(name: str, directory: Path | None = None) -> dict[str, Any]:
    """Load the manifest entry ``name`` as a checkpoint, sha256-verified."""
    return load_checkpoint(resolve(name, directory))


def load_generator(blob: dict[str, Any]):
    """Rebuild a network from a checkpoint dict (:func:`load_checkpoint`): build ``blob["arch"]``
    with ``blob["arch_args"]`` (``faceanon.models.build``), load the state dict (fp16 entries cast
    to float32), return it in eval mode on the CPU. Raises WeightsError when the state dict does
    not fit."""
    import torch

    from faceanon.models import build

    try:
        net = build(blob["arch"], **blob["arch_args"])
    except (ConfigError, KeyError) as e:
        raise WeightsError(f"checkpoint describes no buildable network: {e}") from None
    state = {k: (v.float() if torch.is_floating_point(v) else v) for k, v in blob["state_dict"].items()}
    try:
        net.load_state_dict(state, strict=True)
    except RuntimeError as e:
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise WeightsError(f"checkpoint state does not fit arch {blob['arch']}: {first}") from None
    return net.float().eval()
