"""``python -m photocost``: the same as the ``photocost`` command."""

from .cli import main

main()
