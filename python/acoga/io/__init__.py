"""Maps from files and the coordinates around them: every supported format (``maps``: ROS
map_server yaml, images, npy, Moving AI, text matrices; ``images``, ``ros``), world coordinates
(``world``), the configuration space of a round robot (``configspace``) and Moving AI scenario
files (``scenarios``). Builds on ``acoga.grid``; nothing here plans."""

from .. import grid as _grid
from .configspace import coarsen, inflate
from .maps import LoadedMap, detect_format, load_map
from .scenarios import Scenario, read_scenarios
from .world import MapInfo

_grid.set_file_reader(lambda path, **options: load_map(path, **options).grid)

__all__ = ["LoadedMap", "MapInfo", "Scenario", "coarsen", "detect_format", "inflate", "load_map", "read_scenarios"]
