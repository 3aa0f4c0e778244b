"""README promises ("What it promises") that no other test pins down, through the real Anonymizer.

The detector is a fixed list of boxes (the promises are about what happens after detection); G and
G^s are tiny random-init networks, G's last layer biased so its part map is all background.
"""

import numpy as np
import torch

from faceanon import compositing, models
from faceanon.config import CompositeConfig, RefineConfig
from faceanon.pipeline import Anonymizer
from faceanon.synthesis import Synthesizer
from faceanon.types import N_PARTS, Detections

S = 32


class FixedDetector:
    """Finds the same faces in every frame (in the order given)."""

    def __init__(self, boxes):
        self.faces = Detections(np.asarray(boxes, np.float32), np.full(len(boxes), 0.9, np.float32))

    def detect(self, frame):
        return self.faces


def background_only_synthesizer() -> Synthesizer:
    torch.manual_seed(0)
    G = models.build("resnet_generator", in_channels=3, out_channels=N_PARTS, ngf=4, n_blocks=1)
    last = [m for m in G.modules() if isinstance(m, torch.nn.Conv2d)][-1]
    with torch.no_grad():
        last.bias.fill_(-1e3)
        last.bias[0] = 1e3  # label 0 (background) wins everywhere
    G_s = models.build("spade_generator", size=S, label_channels=N_PARTS, nf=4, z_dim=4, spade_hidden=8)
    return Synthesizer(G, G_s, input_size=S, device="cpu")


def test_face_oval_is_replaced_even_when_the_part_map_is_all_background():
    frame = np.random.default_rng(0).integers(0, 256, (160, 200, 3), dtype=np.uint8)
    box = np.array([60, 40, 140, 130], np.float32)
    synth = background_only_synthesizer()
    assert not synth(np.zeros((1, S, S, 3), np.uint8))[1].any()  # G's map: background only
    anon = Anonymizer(FixedDetector([box]), composite=CompositeConfig(mode="synth", input_size=S, min_synth_px=16),
                      refine=RefineConfig(max_rounds=0), synthesizer=synth)
    res = anon.process(frame)
    assert res.fallbacks == 0  # synthesized, not blurred
    (region, alpha), = res.masks
    oval = compositing.ellipse_alpha(region, box) == 1
    assert oval.sum() > 0.5 * (box[2] - box[0]) * (box[3] - box[1])
    assert (alpha[oval] == 1).all()
    x1, y1, x2, y2 = region
    changed = (res.frame[y1:y2, x1:x2] != frame[y1:y2, x1:x2]).any(-1)
    assert changed[oval].mean() > 0.97


def test_larger_face_is_pasted_over_a_smaller_overlapping_one():
    # Left half red, right half blue, a green stripe: the two faces' blurred contents differ where
    # their boxes overlap, so whichever is pasted last is visible there.
    frame = np.zeros((200, 260, 3), np.uint8)
    frame[:, :130] = (220, 30, 30)
    frame[:, 130:] = (30, 30, 220)
    frame[90:110] = (30, 220, 30)
    large = np.array([40, 40, 150, 160], np.float32)
    small = np.array([120, 70, 170, 125], np.float32)
    cfg = CompositeConfig(mode="blur")
    contents = {}
    for name, box in (("large", large), ("small", small)):
        region = compositing.face_region(box, cfg.mask_scale)
        contents[name] = (region, compositing.blurred(compositing.cut(frame, region), float(max(box[2:] - box[:2]))))
    overlap = (slice(70, 125), slice(120, 150))  # inside both detected boxes: alpha 1 in both mattes

    def at_overlap(name):
        (x1, y1, _, _), content = contents[name]
        return content[overlap[0].start - y1:overlap[0].stop - y1, overlap[1].start - x1:overlap[1].stop - x1]

    assert np.abs(at_overlap("large").astype(int) - at_overlap("small")).mean() > 20  # distinguishable
    for order in ([large, small], [small, large]):  # whatever order the detector gives
        anon = Anonymizer(FixedDetector(order), composite=cfg, refine=RefineConfig(max_rounds=0))
        out = anon.process(frame).frame
        assert np.array_equal(out[overlap], at_overlap("large"))
