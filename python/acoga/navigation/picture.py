"""A drive as a GIF (``acoga navigate --gif``): the belief map growing, the sensed disc, the trail
and the current plan, frame by frame. Drawn pixel by pixel (a cell a square of pixels), with
no figure library: a drive of thousands of steps draws in a second or two.

Colours: a free (or unknown, believed free) cell light grey; a cell the robot knows blocked
black; a cell blocked on the true map that the robot has not seen pale blue; the sensed disc
pale green; the trail blue; the current plan orange; the robot red; the goal magenta.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import List, Optional, Union

import numpy as np

from ..errors import Error
from .drive import Navigation

FREE, KNOWN, HIDDEN, DISC = (242, 242, 242), (30, 30, 30), (190, 205, 230), (205, 238, 205)
TRAIL, PLAN, ROBOT, GOAL = (40, 90, 220), (250, 140, 0), (220, 20, 20), (200, 0, 200)
DEFAULT_MAX_FRAMES = 120


def write_gif(nav: Navigation, file: Union[str, Path], *, max_frames: int = DEFAULT_MAX_FRAMES, fps: float = 10.0,
              scale: Optional[int] = None) -> int:
    """Draw a recorded drive (``navigate(..., record=True)``) into ``file`` (a GIF): at most
    ``max_frames`` frames evenly spaced over its steps, the last included. Returns the frames."""
    from PIL import Image

    log = nav.log
    if log is None:
        raise Error("the drive was not recorded: navigate(..., record=True) keeps what write_gif draws")
    path = Path(file)
    if path.suffix.lower() != ".gif":
        raise Error(f"--gif writes a GIF: {path} does not end in .gif")
    if max_frames < 1:
        raise Error(f"max_frames must be at least 1, got {max_frames}")
    h, w = log.belief.shape
    k = scale or max(1, min(6, 640 // max(h, w)))
    every = max(1, math.ceil((nav.steps + 1) / max_frames))
    shown = sorted(set(range(0, nav.steps + 1, every)) | {nav.steps})
    belief = log.belief.copy()
    hidden = (log.truth == 1) & (belief == 0)
    r = nav.sensor_radius
    dy, dx = np.mgrid[-math.floor(r):math.floor(r) + 1, -math.floor(r):math.floor(r) + 1]
    disc = np.stack([dx[dx * dx + dy * dy <= r * r], dy[dx * dx + dy * dy <= r * r]], axis=1)
    plan_at = 0
    frames: List[Image.Image] = []
    for step in range(nav.steps + 1):
        if step > 0 and step - 1 < len(log.sensed):
            blocked, freed = log.sensed[step - 1]
            for x, y in blocked:
                belief[h - 1 - y, x] = 1
                hidden[h - 1 - y, x] = False
            for x, y in freed:
                belief[h - 1 - y, x] = 0
        if step in log.plans:
            plan_at = step
        if step not in shown:
            continue
        img = np.empty((h, w, 3), np.uint8)
        img[:] = FREE
        img[hidden] = HIDDEN
        img[belief == 1] = KNOWN
        rx, ry = nav.trail_xy[step]
        for ddx, ddy in disc:
            x, y = rx + ddx, ry + ddy
            if 0 <= x < w and 0 <= y < h and belief[h - 1 - y, x] == 0:
                img[h - 1 - y, x] = DISC
        plan = log.plans[plan_at][step - plan_at:]
        for serial in plan:
            x, y = (serial - 1) % w, (serial - 1) // w
            img[h - 1 - y, x] = PLAN
        for x, y in nav.trail_xy[:step + 1]:
            img[h - 1 - y, x] = TRAIL
        gx, gy = (nav.goal - 1) % w, (nav.goal - 1) // w
        img[h - 1 - gy, gx] = GOAL
        img[h - 1 - ry, rx] = ROBOT
        big = np.repeat(np.repeat(img, k, axis=0), k, axis=1)
        m = max(2, k // 2)  # the robot and the goal drawn larger than a cell, to be seen
        for (cx, cy), colour in (((gx, gy), GOAL), ((rx, ry), ROBOT)):
            y0, x0 = (h - 1 - cy) * k, cx * k
            big[max(0, y0 - m):y0 + k + m, max(0, x0 - m):x0 + k + m] = colour
        frames.append(Image.fromarray(big).convert("P", palette=Image.Palette.ADAPTIVE, colors=16))
    frames[0].save(path, save_all=True, append_images=frames[1:], duration=max(1, round(1000 / fps)), loop=0,
                   optimize=True)
    return len(frames)
