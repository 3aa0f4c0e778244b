"""The ``faceanon`` command. The only part of the package that prints, shows progress or exits.

``faceanon INPUT... [-o OUT]`` anonymizes (the ``anonymize`` subcommand is the default, so it need
not be named); the other subcommands train, export, evaluate, generate data and serve live video.
Each subcommand lives in its own module and is imported only when it is run, so ``faceanon
--help`` and the main job start fast and never import training code.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys

import click

# name -> (module, attribute, one-line help). Explicit table, no discovery magic.
COMMANDS: dict[str, tuple[str, str, str]] = {
    "anonymize": ("faceanon.cli.anonymize", "anonymize", "Anonymize files, folders, cameras, stdin (default)."),
    "train": ("faceanon.cli.train", "train", "Train G, F and G^s with the paper's Algorithm 1."),
    "export": ("faceanon.cli.train", "export", "Export trained generators into weights/ for --mode synth."),
    "data": ("faceanon.cli.data", "data", "Generate the offline training dataset."),
    "eval": ("faceanon.cli.eval", "eval_cmd", "Measure identity distance, leaks, preserved features and speed."),
    "live": ("faceanon.cli.live", "live", "Anonymize a live source and serve it to a ground-station page."),
}
DEFAULT = "anonymize"


class FaceanonGroup(click.Group):
    """A group whose default subcommand is ``anonymize`` and whose subcommands load lazily."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return [name for name in COMMANDS if self._available(name)]

    @staticmethod
    def _available(name: str) -> bool:
        return importlib.util.find_spec(COMMANDS[name][0]) is not None

    def get_command(self, ctx: click.Context, name: str) -> click.Command | None:
        if name not in COMMANDS or not self._available(name):
            return None
        module, attr, _ = COMMANDS[name]
        return getattr(importlib.import_module(module), attr)

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        # Help from the table: listing commands must not import torch or training code.
        rows = [(name, COMMANDS[name][2]) for name in self.list_commands(ctx)]
        if rows:
            with formatter.section("Commands"):
                formatter.write_dl(rows)

    def parse_args(self, ctx: click.Context, args: list[str]) -> list[str]:
        if args and args[0] not in COMMANDS and args[0] not in ("--help", "-h", "--version"):
            args = [DEFAULT, *args]
        return super().parse_args(ctx, args)


@click.group(cls=FaceanonGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="faceanon")
def main() -> None:
    """Replace every face in video with a synthesized face that belongs to nobody.

    \b
    faceanon video.mp4 -o out.mp4        anonymize one clip
    faceanon clips/ -o anonymized/       a whole folder (tree mirrored)
    faceanon cam:0 -o -  | ffplay -      a camera, piped as y4m
    """


def run() -> None:  # pragma: no cover - console entry point alias
    main(prog_name="faceanon")


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
