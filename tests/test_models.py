"""The paper's networks at tiny widths: output shapes and ranges, spectral norm everywhere in the
synthesis part, folding it for export, and rebuilding from a checkpoint dict."""

from __future__ import annotations

import pytest
import torch
from torch import nn
from torch.nn.utils import parametrize

from faceanon.errors import ConfigError, WeightsError
from faceanon.models import ARCHS, build, remove_spectral_norm
from faceanon.types import N_PARTS
from faceanon.weights import load_generator


@pytest.fixture(autouse=True)
def _seed_one_thread():
    # Tiny networks gain nothing from threads, and on a shared, oversubscribed machine torch's
    # OpenMP threads spin against each other (measured 0.3 s vs 19 s for the same 3 forwards).
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    torch.manual_seed(0)
    yield
    torch.set_num_threads(threads)


@pytest.mark.parametrize("size", [32, 64])
def test_G_and_F_shapes(size):
    G = build("resnet_generator", in_channels=3, out_channels=N_PARTS, ngf=4, n_blocks=2)
    F = build("resnet_generator", in_channels=N_PARTS, out_channels=3, ngf=4, n_blocks=2, out_activation="tanh")
    x = torch.rand(2, 3, size, size) * 2 - 1
    logits = G(x)
    assert logits.shape == (2, N_PARTS, size, size)
    photo = F(logits.softmax(1))
    assert photo.shape == (2, 3, size, size)
    assert photo.abs().max() <= 1
    with pytest.raises(ValueError):
        G(torch.zeros(1, 4, size, size))


@pytest.mark.parametrize("size,expect", [(32, 2), (64, 6)])
def test_patchgan_shape(size, expect):
    D = build("patchgan", in_channels=N_PARTS, ndf=4)
    assert D(torch.rand(3, N_PARTS, size, size)).shape == (3, 1, expect, expect)


@pytest.mark.parametrize("size", [32, 64, 128])
def test_spade_generator_shape_range_and_noise(size):
    Gs = build("spade_generator", size=size, nf=4, z_dim=8, spade_hidden=8)
    labels = torch.randint(N_PARTS, (2, size, size))
    seg = nn.functional.one_hot(labels, N_PARTS).permute(0, 3, 1, 2).float()
    Gs.eval()
    out = Gs(seg, torch.randn(2, 8))
    assert out.shape == (2, 3, size, size)
    assert out.abs().max() <= 1
    # z=None is the zero noise, deterministic; another z gives another face.
    assert torch.equal(Gs(seg), Gs(seg, torch.zeros(2, 8)))
    assert not torch.allclose(Gs(seg, torch.randn(2, 8)), Gs(seg, torch.randn(2, 8)))
    with pytest.raises(ValueError):
        Gs(seg[:, :, : size // 2, : size // 2])


def test_spade_generator_start_resolution():
    assert build("spade_generator", size=64, nf=2, spade_hidden=4).start == 4  # n_up 4 for S < 128
    assert build("spade_generator", size=256, nf=2, spade_hidden=4).start == 8  # SPADE's S/32
    with pytest.raises(ConfigError):
        build("spade_generator", size=72, nf=2)


def test_multiscale_discriminator_features():
    Ds = build("multiscale_discriminator", in_channels=3, ndf=4, n_layers=4, num_D=3)
    out = Ds(torch.rand(5, 3, 64, 64))
    assert len(out) == 3
    for feats in out:
        assert len(feats) == 5  # 4 conv layers + the score map
        assert feats[-1].shape[:2] == (5, 1)
        assert feats[0].shape[1] == 4
    # scale k sees the image average-pooled k times: its first feature map is smaller.
    assert out[0][0].shape[-1] > out[1][0].shape[-1] > out[2][0].shape[-1]


def _weight_layers(module):
    return [m for m in module.modules() if isinstance(m, (nn.Conv2d, nn.ConvTranspose2d, nn.Linear))]


@pytest.mark.parametrize("arch,args", [
    ("spade_generator", dict(size=64, nf=2, z_dim=4, spade_hidden=4)),
    ("multiscale_discriminator", dict(ndf=4)),
])
def test_spectral_norm_on_every_layer_of_synthesis_part(arch, args):
    net = build(arch, **args)
    layers = _weight_layers(net)
    assert len(layers) > 10
    missing = [type(m).__name__ for m in layers if not parametrize.is_parametrized(m, "weight")]
    assert missing == []
    plain = build(arch, **args, spectral_norm=False)
    assert not any(parametrize.is_parametrized(m, "weight") for m in _weight_layers(plain))


def test_segmentation_part_has_no_spectral_norm():
    G = build("resnet_generator", ngf=4, n_blocks=1)
    assert not any(parametrize.is_parametrized(m, "weight") for m in _weight_layers(G))


def test_remove_spectral_norm_keeps_the_eval_function():
    Gs = build("spade_generator", size=32, nf=2, z_dim=4, spade_hidden=4)
    seg = nn.functional.one_hot(torch.randint(N_PARTS, (2, 32, 32)), N_PARTS).permute(0, 3, 1, 2).float()
    z = torch.randn(2, 4)
    Gs.train()
    for _ in range(3):  # a few power iterations, as training does
        Gs(seg, z)
    Gs.eval()
    with torch.no_grad():
        ref = Gs(seg, z)
        folded = remove_spectral_norm(Gs)
        out = folded(seg, z)
    torch.testing.assert_close(out, ref, rtol=1e-5, atol=1e-5)
    plain = build("spade_generator", size=32, nf=2, z_dim=4, spade_hidden=4, spectral_norm=False)
    assert set(plain.state_dict()) == set(folded.state_dict())


def test_vgg16_features_layout():
    psi = build("vgg16_features")
    assert len(psi.convs) == 13
    assert not any(p.requires_grad for p in psi.parameters())
    tiny = build("vgg16_features", widths=(2, 4, 4, 4, 4))
    feats = tiny(torch.rand(1, 3, 32, 32) * 2 - 1)
    assert [tuple(f.shape[1:]) for f in feats] == [(2, 32, 32), (4, 16, 16), (4, 8, 8), (4, 4, 4), (4, 2, 2)]


def test_build_table_and_errors():
    assert set(ARCHS) >= {"resnet_generator", "patchgan", "spade_generator", "multiscale_discriminator"}
    with pytest.raises(ConfigError):
        build("unet")
    with pytest.raises(ConfigError):
        build("patchgan", colour=3)


def test_load_generator_from_fp16_checkpoint_dict():
    args = dict(size=32, nf=2, z_dim=0, spade_hidden=4, spectral_norm=False)
    net = build("spade_generator", **args).eval()
    blob = {"arch": "spade_generator", "arch_args": args,
            "state_dict": {k: v.half() for k, v in net.state_dict().items()}}
    loaded = load_generator(blob)
    assert not loaded.training
    assert all(p.dtype == torch.float32 for p in loaded.parameters())
    seg = nn.functional.one_hot(torch.randint(N_PARTS, (1, 32, 32)), N_PARTS).permute(0, 3, 1, 2).float()
    with torch.no_grad():
        torch.testing.assert_close(loaded(seg), net(seg), atol=2e-2, rtol=0)
    bad = dict(blob, state_dict={k: v for k, v in list(blob["state_dict"].items())[1:]})
    with pytest.raises(WeightsError):
        load_generator(bad)
    with pytest.raises(WeightsError):
        load_generator(dict(blob, arch="nope"))
