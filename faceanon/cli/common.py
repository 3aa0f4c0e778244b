"""Shared CLI plumbing: turning typed library errors into one stderr line and an exit code."""

from __future__ import annotations

import functools
import signal
import sys
import threading
from collections.abc import Callable
from typing import Any

import click

from faceanon.errors import FaceanonError, InputError


def fail(message: str, code: int = 1) -> None:
    """Print ``faceanon: error: <message>`` (one line) to stderr and exit with ``code``."""
    click.echo(f"faceanon: error: {' '.join(str(message).split())}", err=True)
    sys.exit(code)


class Terminated(KeyboardInterrupt):
    """SIGTERM, SIGHUP or SIGQUIT, raised in the main thread like Ctrl-C's KeyboardInterrupt, so
    every cleanup that Ctrl-C runs (sinks abort and delete their hidden partial file, sources kill
    their ffmpeg) runs for them too. ``signum`` says which."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


STOP_SIGNALS = tuple(getattr(signal, n) for n in ("SIGTERM", "SIGHUP", "SIGQUIT") if hasattr(signal, n))


def _on_stop_signal(signum, frame) -> None:
    # Once only: a second signal must not cut the cleanup of the first short.
    for s in STOP_SIGNALS:
        signal.signal(s, signal.SIG_IGN)
    raise Terminated(signum)


def catch_stop_signals() -> None:
    """Make SIGTERM/SIGHUP/SIGQUIT act like Ctrl-C (main thread only; no-op elsewhere)."""
    if threading.current_thread() is not threading.main_thread():
        return
    for s in STOP_SIGNALS:
        signal.signal(s, _on_stop_signal)


def user_errors(func: Callable[..., Any]) -> Callable[..., Any]:
    """Decorator for subcommands: FaceanonError -> one line + its exit code; Ctrl-C -> exit 130;
    SIGTERM/SIGHUP/SIGQUIT -> the same cleanup as Ctrl-C, one line, exit 128 + the signal."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        catch_stop_signals()
        try:
            return func(*args, **kwargs)
        except FaceanonError as e:
            fail(str(e), e.exit_code)
        except Terminated as e:
            try:  # after SIGHUP the terminal may be gone: the exit code still tells
                click.echo(f"faceanon: stopped by {signal.Signals(e.signum).name}", err=True)
            except OSError:
                pass
            sys.exit(128 + e.signum)
        except KeyboardInterrupt:
            click.echo("faceanon: interrupted", err=True)
            sys.exit(130)
        except BrokenPipeError:
            # The reader of `-o -` went away: nothing more to write, not an error of ours.
            sys.exit(141)

    return wrapper


def existing(path: str | None, kind: str, option: str) -> None:
    """InputError unless ``path`` (when given) is an existing ``kind`` ("file" or "folder"): one
    line, instead of click's multi-line usage block for ``click.Path(exists=True)``."""
    import os

    if path is None or (os.path.isdir(path) if kind == "folder" else os.path.isfile(path)):
        return
    what = f"no such {kind}" if not os.path.exists(path) else f"not a {kind}"
    raise InputError(f"{option} {path}: {what}")
