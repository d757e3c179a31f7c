"""Red Bull Stratos with a body that changes position: one drag area above the speed peak, another
below it.

One calibrated drag area (:func:`skydyn.studies.validation.stratos.stratos_case`) matches the
maximum speed but falls too fast below it and ends the freefall short of its 260 s
(docs/validation.md). Below the peak Baumgartner's position changed (a flat spin, then a stable
fall; the Red Bull Stratos summit report): here the drag area stays the calibrated one down to
the altitude of maximum speed, then changes linearly over :data:`TRANSITION` of height to a
second area, calibrated to the observed freefall time. Two observations, two numbers: this is a
fit that shows the schedule at work, not a validation of it.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from ...models.schedule import DragSchedule
from ...results import JumpResult
from ...scenario import Scenario
from ...simulation import simulate
from .data import STRATOS_OBSERVATIONS, STRATOS_PULL_ALTITUDE
from .stratos import stratos_case

__all__ = ["TRANSITION", "StratosPositions", "stratos_positions"]

#: The height over which the drag area changes below the peak [m]: an assumption (the flat spin
#: began about a minute after exit, some 5 km below the peak).
TRANSITION = 5000.0


@dataclass(frozen=True, eq=False)
class StratosPositions:
    """The two drag areas [m^2] and the jump they give."""

    above: float
    below: float
    result: JumpResult


def _scenario(base: Scenario, above: float, below: float, peak_height: float) -> Scenario:
    """The freefall alone (the run ends at the pull) with the two drag areas."""
    scenario = dataclasses.replace(base, canopies=(), ground_altitude=STRATOS_PULL_ALTITUDE)
    ground = STRATOS_PULL_ALTITUDE
    schedule = DragSchedule(
        "height", ((peak_height - ground, above), (peak_height - ground - TRANSITION, below))
    )
    return dataclasses.replace(scenario, jumper=dataclasses.replace(scenario.jumper, drag_schedule=schedule))


def stratos_positions() -> StratosPositions:
    """Calibrate the drag area below the speed peak on the 260 s freefall (constant C_D)."""
    from scipy.optimize import brentq

    case = stratos_case()
    base = case.result.scenario
    above = case.drag_area
    peak = case.result.summary.max_speed_altitude
    target = STRATOS_OBSERVATIONS["freefall_time"].value

    def excess(log_below: float) -> float:
        result = simulate(_scenario(base, above, math.exp(log_below), peak))
        return math.log(result.summary.final_time / target)

    below = math.exp(brentq(excess, math.log(above), math.log(20.0 * above), xtol=1e-7))
    return StratosPositions(above, below, simulate(_scenario(base, above, below, peak)))
