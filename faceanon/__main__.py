"""``python -m faceanon`` runs the ``faceanon`` command."""

from faceanon.cli import main

main(prog_name="faceanon")
