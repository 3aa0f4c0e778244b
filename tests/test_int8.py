"""int8 G and G^s (``--synth-precision``): which CPUs take them, that they count only for the
generators they were quantized from, that a damaged file is refused, and that the shipped ones
draw what the float networks draw on real photos."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from faceanon import inference, synthesis, weights
from faceanon.errors import ConfigError, DeviceError, WeightsError
from faceanon.pipeline import load_anonymizer
from faceanon.types import N_PARTS
from tests.test_synthesis import S, context_weights_dir, tiny_weights

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"

needs_openvino = pytest.mark.skipif(not inference.available(), reason="OpenVINO is not installed (fast extra)")


def test_int8_is_fast_only_where_the_cpu_has_int8_dot_products(tmp_path):
    for flags, fast in (("fpu avx2 avx512f avx512_vnni", True), ("fpu avx2 amx_bf16 amx_int8", True),
                        ("fpu avx2 avx_vnni", True), ("fpu avx2 avx512f avx512_bf16", False)):
        info = tmp_path / f"{len(flags)}{fast}"
        info.write_text(f"processor\t: 0\nflags\t\t: {flags}\n")
        assert inference.int8_fast(str(info)) is (fast and inference.available()), flags
    assert inference.int8_fast(str(tmp_path / "missing")) is False
    (tmp_path / "noflags").write_text("processor\t: 0\n")
    assert inference.int8_fast(str(tmp_path / "noflags")) is False


def _fake_int8(wdir: Path) -> None:
    """The folder's float IR installed as its "int8" files (valid IR, so the plumbing runs), each
    listed as quantized from the folder's own generator."""
    compiled = synthesis.compiled_generators(wdir)
    manifest = weights.read_manifest(wdir)
    for source, ir in ((synthesis.G_FILE, compiled.G), (synthesis.G_S_FILE, compiled.G_s)):
        xml = wdir / synthesis.INT8_FILES[source]
        shutil.copy(ir, xml)
        shutil.copy(ir.with_suffix(".bin"), xml.with_suffix(".bin"))
        for path in (xml, xml.with_suffix(".bin")):
            weights.add_to_manifest(path, role="test", licence="test", source="tests/test_int8.py",
                                    quantized_from=manifest[source]["sha256"])


@needs_openvino
def test_int8_files_count_only_for_the_generators_they_were_quantized_from(tmp_path, monkeypatch):
    monkeypatch.setenv("FACEANON_CACHE", str(tmp_path / "cache"))
    wdir = context_weights_dir(tmp_path / "w")
    crops = np.random.default_rng(0).integers(0, 256, (2, S, S, 3), dtype=np.uint8)
    assert not synthesis.int8_installed(wdir)
    with pytest.raises(WeightsError, match="tools/quantize_generators.py"):
        synthesis.load_synthesizer(wdir, precision="int8")
    _fake_int8(wdir)
    assert synthesis.int8_installed(wdir)
    float_ = synthesis.load_synthesizer(wdir, precision="float", seed=1)
    int8 = synthesis.load_synthesizer(wdir, precision="int8", seed=1)
    assert (float_.precision, int8.precision) in (("bf16", "int8"), ("fp32", "int8"))
    np.testing.assert_array_equal(int8(crops)[0], float_(crops)[0])  # the same IR under both names
    # auto: int8 only where the CPU runs it fast; the default is float even there
    monkeypatch.setattr(inference, "int8_fast", lambda: True)
    assert synthesis.load_synthesizer(wdir, precision="auto").precision == "int8"
    assert synthesis.load_synthesizer(wdir).precision != "int8"
    monkeypatch.setattr(inference, "int8_fast", lambda: False)
    assert synthesis.load_synthesizer(wdir, precision="auto").precision != "int8"
    # new generators exported into the folder: the old int8 files no longer count
    other = tiny_weights(tmp_path / "other", g_s=("context_spade_generator",
                                                  dict(size=S, label_channels=N_PARTS, nf=4, spade_hidden=6)))
    shutil.copy(other / synthesis.G_S_FILE, wdir / synthesis.G_S_FILE)
    manifest = json.loads((wdir / "manifest.json").read_text())
    manifest["files"][synthesis.G_S_FILE] = weights.read_manifest(other)[synthesis.G_S_FILE]
    (wdir / "manifest.json").write_text(json.dumps(manifest))
    assert not synthesis.int8_installed(wdir)
    assert synthesis.load_synthesizer(wdir, precision="auto").precision != "int8"  # float, the new generators
    with pytest.raises(WeightsError, match="quantized from"):
        synthesis.load_synthesizer(wdir, precision="int8")


@needs_openvino
def test_int8_files_that_fail_their_check_are_refused(tmp_path, monkeypatch):
    monkeypatch.setenv("FACEANON_CACHE", str(tmp_path / "cache"))
    wdir = context_weights_dir(tmp_path / "w")
    _fake_int8(wdir)
    monkeypatch.setattr(inference, "int8_fast", lambda: True)
    bin_ = wdir / synthesis.INT8_FILES[synthesis.G_S_FILE].replace(".xml", ".bin")
    bin_.write_bytes(bin_.read_bytes() + b"x")
    for precision in ("int8", "auto"):  # auto too: a damaged file is the user's to know about
        with pytest.raises(WeightsError, match="sha256"):
            synthesis.load_synthesizer(wdir, precision=precision)
    assert synthesis.load_synthesizer(wdir, precision="float").precision != "int8"


def test_int8_runs_in_openvino_on_the_cpu_only(tmp_path):
    wdir = context_weights_dir(tmp_path / "w")
    with pytest.raises(DeviceError, match="OpenVINO"):
        synthesis.load_synthesizer(wdir, engine="torch", precision="int8")
    with pytest.raises(ConfigError, match="precision"):
        synthesis.load_synthesizer(wdir, precision="int4")


def _shipped_or_skip():
    if not inference.available():
        pytest.skip("OpenVINO is not installed (fast extra)")
    if not synthesis.int8_installed(ROOT / "weights"):
        pytest.skip("no int8 generators are shipped for these weights")


def test_the_shipped_int8_generators_draw_what_float_draws_on_real_photos():
    """On real photos the int8 drawing stays close to the float one inside the redrawn face (both
    far from the original), and the rest of the frame is untouched by either. One donor for both
    (no picker), so what differs is the networks alone."""
    _shipped_or_skip()
    anons = {q: load_anonymizer("synth", device="cpu", tracking=False, synth_precision=q, seed=3, pick=0)
             for q in ("float", "int8")}
    assert anons["int8"].synthesizer.precision == "int8"
    assert anons["float"].synthesizer.precision != "int8"
    for name in ("obama", "biden"):
        img = cv2.cvtColor(cv2.imread(str(DATA / f"{name}.jpg")), cv2.COLOR_BGR2RGB)
        out = {q: a.process(img) for q, a in anons.items()}
        assert out["int8"].fallbacks == 0 and len(out["int8"].regions) >= 1
        (region, alpha), = [m for m in out["int8"].masks if m[1].max() > 0][:1]
        x1, y1, x2, y2 = (int(v) for v in region)
        inside = alpha > 0.5
        f, q, o = (a[y1:y2, x1:x2].astype(np.float32) for a in (out["float"].frame, out["int8"].frame, img))
        d_fq = np.abs(f - q).mean(-1)[inside].mean()
        d_fo = np.abs(f - o).mean(-1)[inside].mean()
        assert d_fq < 0.4 * d_fo, (name, d_fq, d_fo)  # measured: 5.8 / 23.0 (obama), 6.4 / 21.7 (biden)
        assert d_fq > 0  # really another network
        outside = np.ones(img.shape[:2], bool)
        for r, _ in out["int8"].masks + out["float"].masks:
            a1, b1, a2, b2 = (int(v) for v in r)
            outside[max(0, b1):b2, max(0, a1):a2] = False
        assert np.array_equal(out["int8"].frame[outside], img[outside])


def test_the_cli_takes_a_synth_precision(tmp_path):
    _shipped_or_skip()
    out = tmp_path / "o.jpg"
    done = subprocess.run([sys.executable, "-m", "faceanon", str(DATA / "obama.jpg"), "-o", str(out),
                           "--synth-precision", "int8", "-q"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert cv2.imread(str(out)) is not None
    bad = subprocess.run([sys.executable, "-m", "faceanon", str(DATA / "obama.jpg"), "-o", str(tmp_path / "b.jpg"),
                          "--synth-precision", "int4"], capture_output=True, text=True, timeout=120)
    assert bad.returncode != 0 and "synth-precision" in bad.stderr and "Traceback" not in bad.stderr
    assert not (tmp_path / "b.jpg").exists()
