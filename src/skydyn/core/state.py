"""The state vector's named components (re-exported by :mod:`skydyn.core.layout`).

Geometric altitude [m, up] and downward speed [m/s], then the horizontal position [m] and ground
velocity [m/s] in a local east-north-up frame over a flat Earth. A jump with no horizontal motion
integrates only the first ``VERTICAL_STATE`` components.
"""

from __future__ import annotations

ALTITUDE = 0
DOWNWARD_SPEED = 1
EAST = 2
NORTH = 3
EAST_SPEED = 4
NORTH_SPEED = 5
N_STATE = 6
VERTICAL_STATE = 2  # the components a jump without horizontal motion integrates
