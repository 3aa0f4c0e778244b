"""OpenVINO engine (faceanon.inference): torch modules traced and cached, any batch size, answers
that match torch, and the Synthesizer's openvino engine against its torch engine (tiny random-init
networks)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from faceanon import inference, models
from faceanon.errors import DeviceError
from faceanon.synthesis import Synthesizer
from faceanon.types import N_PARTS

pytestmark = pytest.mark.skipif(not inference.available(), reason="OpenVINO is not installed (fast extra)")
S = 32


def tiny_net() -> torch.nn.Module:
    torch.manual_seed(0)
    return torch.nn.Sequential(torch.nn.Conv2d(3, 8, 3, padding=1), torch.nn.LeakyReLU(0.2),
                               torch.nn.Conv2d(8, 2, 3, padding=1), torch.nn.Tanh()).eval()


def test_traced_module_matches_torch_for_any_batch_and_is_cached(tmp_path, monkeypatch):
    net = tiny_net()
    example = torch.zeros(1, 3, 16, 16)
    model = inference.OpenVinoModel.from_torch(net, (example,), cache=tmp_path, precision="fp32")
    assert len(list(tmp_path.glob("*.xml"))) == 1
    for n in (1, 3, 5):  # the batch stays free
        x = torch.rand(n, 3, 16, 16) * 2 - 1
        (out,) = model(x.numpy())
        with torch.no_grad():
            np.testing.assert_allclose(out, net(x).numpy(), atol=1e-5)

    import openvino

    def no_tracing(*args, **kwargs):
        raise AssertionError("traced again despite the cache")

    monkeypatch.setattr(openvino, "convert_model", no_tracing)
    again = inference.OpenVinoModel.from_torch(net, (example,), cache=tmp_path, precision="fp32")
    x = torch.rand(2, 3, 16, 16)
    np.testing.assert_allclose(again(x.numpy())[0], model(x.numpy())[0], atol=1e-6)

    with torch.no_grad():  # other weights: another cache entry, never the first one's answers
        net[0].bias.add_(1.0)
    monkeypatch.undo()
    other = inference.OpenVinoModel.from_torch(net, (example,), cache=tmp_path, precision="fp32")
    assert len(list(tmp_path.glob("*.xml"))) == 2
    with torch.no_grad():
        np.testing.assert_allclose(other(x.numpy())[0], net(x).numpy(), atol=1e-5)


def test_a_damaged_or_unwritable_cache_is_no_error(tmp_path):
    net = tiny_net()
    example = (torch.zeros(1, 3, 16, 16),)
    inference.OpenVinoModel.from_torch(net, example, cache=tmp_path, precision="fp32")
    for f in tmp_path.iterdir():
        f.write_bytes(b"not a model")
    x = torch.rand(1, 3, 16, 16)
    model = inference.OpenVinoModel.from_torch(net, example, cache=tmp_path, precision="fp32")
    with torch.no_grad():
        np.testing.assert_allclose(model(x.numpy())[0], net(x).numpy(), atol=1e-5)
    blocked = tmp_path / "file"
    blocked.write_text("a file where the cache folder would be")
    model = inference.OpenVinoModel.from_torch(net, example, cache=blocked / "sub", precision="fp32")
    with torch.no_grad():
        np.testing.assert_allclose(model(x.numpy())[0], net(x).numpy(), atol=1e-5)


def test_unknown_precision_is_a_device_error(tmp_path):
    with pytest.raises(DeviceError, match="bf16 or fp32"):
        inference.OpenVinoModel.from_torch(tiny_net(), (torch.zeros(1, 3, 8, 8),), cache=tmp_path, precision="int4")


def tiny_synthesizer(engine: str, bf16: bool) -> Synthesizer:
    torch.manual_seed(0)
    G = models.build("resnet_generator", in_channels=3, out_channels=N_PARTS, ngf=4, n_blocks=1)
    G_s = models.build("context_spade_generator", size=S, label_channels=N_PARTS, nf=4, spade_hidden=8)
    return Synthesizer(G, G_s, input_size=S, engine=engine, bf16=bf16)


@pytest.mark.parametrize("bf16", [False, True])
def test_openvino_synthesizer_draws_what_the_torch_one_draws(tmp_path, monkeypatch, bf16):
    if bf16 and not inference.bf16_supported():
        pytest.skip("no bf16 kernels for OpenVINO on this CPU")
    monkeypatch.setenv("FACEANON_CACHE", str(tmp_path))
    crops = np.random.default_rng(0).integers(0, 256, (3, S, S, 3), dtype=np.uint8)
    ref = tiny_synthesizer("torch", bf16=False)  # torch fp32: the reference
    out = tiny_synthesizer("openvino", bf16=bf16)
    a, b = ref(crops, keys=[1, 2, 3]), out(crops, keys=[1, 2, 3])
    np.testing.assert_array_equal(a[2] > 0, b[2] > 0)  # the same region is redrawn
    diff = np.abs(a[0].astype(int) - b[0].astype(int))
    assert diff.mean() < (1.5 if bf16 else 0.1) and diff.max() <= (24 if bf16 else 2)
    assert (tmp_path / "openvino").is_dir()


def test_openvino_synthesizer_runs_at_most_batch_faces_per_call(tmp_path, monkeypatch):
    """More faces than synthesis.BATCH (a crowd after a scene cut) go through G and G^s in chunks,
    so the compile never holds a larger batch's activations, with the answers of one big call."""
    from faceanon import synthesis

    monkeypatch.setenv("FACEANON_CACHE", str(tmp_path))
    crops = np.random.default_rng(1).integers(0, 256, (5, S, S, 3), dtype=np.uint8)
    monkeypatch.setattr(synthesis, "BATCH", 5)
    whole = tiny_synthesizer("openvino", bf16=False)(crops)  # one call of all five
    batches = []
    real_call = inference.OpenVinoModel.__call__

    def spy(self, *arrays):
        batches.append(len(arrays[0]))
        return real_call(self, *arrays)

    monkeypatch.setattr(synthesis, "BATCH", 2)
    chunked_synth = tiny_synthesizer("openvino", bf16=False)
    monkeypatch.setattr(inference.OpenVinoModel, "__call__", spy)
    chunked = chunked_synth(crops)
    assert batches == [2, 2, 1, 2, 2, 1]  # G, then G^s, each in chunks of at most 2
    for a, b in zip(whole, chunked, strict=True):
        np.testing.assert_allclose(a.astype(float), b.astype(float), atol=1)


def test_openvino_engine_is_cpu_only_and_engines_are_named():
    G = models.build("resnet_generator", in_channels=3, out_channels=N_PARTS, ngf=4, n_blocks=1)
    G_s = models.build("context_spade_generator", size=S, label_channels=N_PARTS, nf=4, spade_hidden=8)
    with pytest.raises(DeviceError, match="unknown synthesis engine"):
        Synthesizer(G, G_s, input_size=S, engine="tensorrt")
    with pytest.raises(DeviceError, match="CPU only"):
        Synthesizer(G, G_s, input_size=S, engine="openvino", device="meta")


def test_cache_keeps_the_most_recently_used_entries(tmp_path):
    for i in range(inference.CACHE_KEEP + 3):
        net = tiny_net()
        with torch.no_grad():
            net[0].bias.fill_(i)
        inference.OpenVinoModel.from_torch(net, (torch.zeros(1, 3, 8, 8),), cache=tmp_path, precision="fp32")
    assert len(list(tmp_path.glob("*.xml"))) == len(list(tmp_path.glob("*.bin"))) == inference.CACHE_KEEP
    assert not list(tmp_path.glob("*.tmp.*"))


def test_tracing_sends_no_telemetry_and_forks_nothing(tmp_path, monkeypatch):
    """OpenVINO's converter reports usage from forked processes unless opted out; a fork of this
    multithreaded process deadlocked. faceanon.inference opts out before openvino is imported."""
    import multiprocessing
    import os
    import time

    started = []
    monkeypatch.setattr(multiprocessing.Process, "start", lambda self: started.append(self))
    net = tiny_net()
    with torch.no_grad():
        net[0].bias.fill_(0.123)  # not in any cache: traced here
    inference.OpenVinoModel.from_torch(net, (torch.zeros(1, 3, 8, 8),), cache=tmp_path, precision="fp32")
    time.sleep(0.5)  # the reports are sent from a thread pool
    assert os.environ["OPENVINO_TELEMETRY_OPTOUT"] == "1"
    assert started == []


def test_whole_images_get_a_static_compile_with_the_same_answers():
    import openvino as ov

    net = tiny_net()
    with torch.no_grad():
        traced = ov.convert_model(net, example_input=(torch.zeros(1, 3, 8, 8),))
    traced.reshape({traced.inputs[0]: ov.PartialShape([-1, 3, -1, -1])})  # any batch and size, as CenterFace
    model = inference.OpenVinoModel(traced, precision="fp32")
    x = torch.rand(1, 3, 512, 520)  # a whole image
    batch, crop = torch.rand(3, 3, 512, 520), torch.rand(1, 3, 64, 64)
    with torch.no_grad():
        want = [net(t).numpy() for t in (x, batch, crop)]
    for _ in range(3):
        for t, w in zip((x, batch, crop), want, strict=True):
            np.testing.assert_allclose(model(t.numpy())[0], w, atol=1e-5)
    assert list(model._local.static) == [((1, 3, 512, 520),)]  # batches and small crops: dynamic
    for size in range(513, 513 + inference.STATIC_MAX + 2):  # never more than STATIC_MAX static compiles
        model(np.zeros((1, 3, size, 512), np.float32))
    assert len(model._local.static) == inference.STATIC_MAX


def test_auto_falls_back_when_openvino_cannot_compile(monkeypatch):
    """OpenVINO is a speed-up only: when it fails, "auto" runs the same networks in fp32 / torch
    (with a warning); asked for by name, the failure is raised."""
    from faceanon.config import DetectionConfig
    from faceanon.detection import load_detector
    from faceanon.detection.load import resolve_precision

    if resolve_precision("auto") != "bf16":
        pytest.skip("precision auto is not bf16 on this machine")

    def broken(*args, **kwargs):
        raise RuntimeError("no kernels today")

    monkeypatch.setattr(inference.OpenVinoModel, "__init__", broken)
    with pytest.warns(RuntimeWarning, match="running it in fp32"):
        det = load_detector(DetectionConfig())
    assert "openvino" not in det.inner.name
    with pytest.raises(RuntimeError, match="no kernels"):
        load_detector(DetectionConfig(precision="bf16"))


def test_cpu_flags_without_bf16_skip_asking_openvino(tmp_path):
    info = tmp_path / "cpuinfo"
    info.write_text("processor\t: 0\nflags\t\t: fpu sse2 avx2 fma\n")
    assert inference._x86_without_bf16(str(info))
    info.write_text("processor\t: 0\nflags\t\t: fpu avx2 avx512f avx512_bf16 amx_tile\n")
    assert not inference._x86_without_bf16(str(info))
    info.write_text("processor\t: 0\nFeatures\t: fp asimd bf16\n")  # ARM: no x86 flags, OpenVINO is asked
    assert not inference._x86_without_bf16(str(info))
    assert not inference._x86_without_bf16(str(tmp_path / "missing"))
