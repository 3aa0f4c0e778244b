"""Shared CLI plumbing: turning typed library errors into one stderr line and an exit code."""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from typing import Any

import click

from faceanon.errors import FaceanonError, InputError


def fail(message: str, code: int = 1) -> None:
    """Print ``faceanon: error: <message>`` (one line) to stderr and exit with ``code``."""
    click.echo(f"faceanon: error: {' '.join(str(message).split())}", err=True)
    sys.exit(code)


def user_errors(func: Callable[..., Any]) -> Callable[..., Any]:
    """Decorator for subcommands: FaceanonError -> one line + its exit code; Ctrl-C -> exit 130."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except FaceanonError as e:
            fail(str(e), e.exit_code)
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
