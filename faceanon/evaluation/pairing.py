"""Which files are evaluated against which: ORIGINAL <-> ANONYMIZED pairs, or the inputs of ``--run``."""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

from faceanon.errors import InputError

ANON_SUFFIXES = ("_anonymized", ".anonymized", "-anonymized", "_anon", ".anon", "-anon")


@dataclass
class Pair:
    """One original file and its anonymized counterpart; ``name`` is the relative path shown in
    reports; ``label`` the identity (top folder) when the inputs are one folder per person."""

    original: Path
    anonymized: Path | None
    name: str
    label: str | None = None


def slug(name: str) -> str:
    """``name`` as a safe file-name stem (for crops and plots)."""
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("_") or "item"


def _strip_anon(stem: str) -> str:
    for suffix in ANON_SUFFIXES:
        if stem.endswith(suffix) and len(stem) > len(suffix):
            return stem[: -len(suffix)]
    return stem


def _label(rel: Path) -> str | None:
    return rel.parts[0] if len(rel.parts) >= 2 else None


def match_inputs(original: str | os.PathLike, anonymized: str | os.PathLike) -> list[Pair]:
    """Pair ORIGINAL with ANONYMIZED: two files, or two folders whose media files are matched by
    relative path, then by relative path without extension (``a/b.mov`` <-> ``a/b.mp4``), then
    with an ``_anonymized``-style suffix dropped. Every original needs a counterpart; extra
    anonymized files are ignored. Raises :class:`InputError` (one line) otherwise.
    """
    from faceanon.media import classify, list_media

    o, a = Path(original), Path(anonymized)
    for p, what in ((o, "original"), (a, "anonymized")):
        if not p.exists():
            raise InputError(f"{what} {p}: no such file or folder")
    ko, ka = classify(o), classify(a)
    if (ko == "dir") != (ka == "dir"):
        raise InputError(f"original {o} is {'a folder' if ko == 'dir' else 'a file'} but anonymized {a} is "
                         f"{'a folder' if ka == 'dir' else 'a file'}: give two files or two folders")
    if ko != "dir":
        return [Pair(o, a, o.name)]
    files_o = list_media(o)
    if not files_o:
        raise InputError(f"original folder {o}: no images or videos in it")
    files_a = list_media(a)
    by_rel = {p.relative_to(a).as_posix(): p for p in files_a}
    by_stem: dict[str, Path] = {}
    for p in files_a:
        rel = p.relative_to(a).with_suffix("")
        by_stem.setdefault(rel.as_posix(), p)
        by_stem.setdefault(rel.with_name(_strip_anon(rel.name)).as_posix(), p)
    pairs = []
    for p in files_o:
        rel = p.relative_to(o)
        match = by_rel.get(rel.as_posix()) or by_stem.get(rel.with_suffix("").as_posix())
        if match is None:
            raise InputError(f"no anonymized file for {rel.as_posix()} in {a} (files are matched by "
                             "relative path and name)")
        pairs.append(Pair(p, match, rel.as_posix(), _label(rel)))
    return pairs


def list_inputs(path: str | os.PathLike) -> list[Pair]:
    """The files ``--run`` anonymizes: one file, or every media file of a folder."""
    from faceanon.media import classify, list_media

    p = Path(path)
    if not p.exists():
        raise InputError(f"input {p}: no such file or folder")
    if classify(p) != "dir":
        return [Pair(p, None, p.name)]
    files = list_media(p)
    if not files:
        raise InputError(f"input folder {p}: no images or videos in it")
    return [Pair(f, None, f.relative_to(p).as_posix(), _label(f.relative_to(p))) for f in files]
