"""Typed errors. Library code raises these; only ``faceanon.cli`` turns them into one stderr line
and an exit code. Messages are written for the user: one line, saying what is wrong and with what.
"""


class FaceanonError(Exception):
    """Base of every error a user can cause or fix. ``exit_code`` is what the CLI exits with."""

    exit_code = 1


class InputError(FaceanonError):
    """Missing, unreadable, corrupt or empty input (file, folder, device, URL, pipe)."""

    exit_code = 2


class OutputError(FaceanonError):
    """Output that cannot be written, or that would overwrite the input."""

    exit_code = 3


class WeightsError(FaceanonError):
    """Weight files missing, not in the manifest, failing their sha256, or of the wrong format."""

    exit_code = 4


class DeviceError(FaceanonError):
    """A compute device was asked for that is not available (e.g. ``--device cuda`` without CUDA)."""

    exit_code = 5


class SynthesisError(FaceanonError):
    """A face could not be synthesized. The pipeline catches it and fills the face (fail closed)."""


class ConfigError(FaceanonError):
    """An option or configuration value that makes no sense."""

    exit_code = 2
