"""The ``acoga`` command: ``main`` parses the arguments and runs a subcommand (``main.py``);
``maps.py`` holds the map and world-coordinate options that ``plan`` shares."""

from .main import main

__all__ = ["main"]
