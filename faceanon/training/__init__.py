"""Training of the paper's networks (§III-B..D, Algorithm 1). Never imported by faceanon.pipeline.

* :mod:`~faceanon.training.config` — TrainConfig.
* :mod:`~faceanon.training.data` — parts / CelebAMask-HQ readers, the (x, y, x~) sampler.
* :mod:`~faceanon.training.losses` — every loss term, citing its equation.
* :mod:`~faceanon.training.steps` — the segmentation and synthesis learning parts, Algorithm-1 step.
* :mod:`~faceanon.training.loop` — Trainer, ``train``, ``export``.
* :mod:`~faceanon.training.vgg` — VGG16 weights for ψ (fetched, verified, converted).
"""
