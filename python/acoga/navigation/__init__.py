"""A robot that learns its map as it drives (``acoga navigate``): the drive (:mod:`.drive`)
and the scenario families it is benchmarked on (:mod:`.families`)."""

from .drive import (
    MIN_SENSOR_RADIUS,
    PRIORS,
    REPLANNERS,
    Change,
    ChangeSource,
    DriveLog,
    Navigation,
    navigate,
    read_changes,
)
from .families import FAMILIES, Scenario, appearing_obstacles, stale_prior, unknown_terrain
from .picture import write_gif

__all__ = ["MIN_SENSOR_RADIUS", "PRIORS", "REPLANNERS", "Change", "ChangeSource", "DriveLog", "Navigation",
           "navigate", "read_changes", "FAMILIES", "Scenario", "appearing_obstacles", "stale_prior", "unknown_terrain",
           "write_gif"]
