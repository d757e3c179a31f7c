"""A canopy's opening load against deployment speed and altitude: the chart a rigger asks for.

For every (altitude, speed) of a grid, the jump's main canopy is deployed at that altitude (above
sea level) from that downward speed, at the instant of exit, and simulated through its opening by
the compiled core; :func:`skydyn.openings.openings` reports the load. The canopy keeps the jump's
line-stretch delay, so the speed at line stretch differs a little from the deployment speed.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from ..checks import ParameterError
from ..models.triggers import TimeTrigger
from ..openings import Opening, openings
from ..simulation import Scenario, simulate

__all__ = ["OpeningRow", "opening_table"]

#: Time after deployment simulated [s]: long enough for the slowest opening of the presets.
SIMULATED = 40.0


@dataclass(frozen=True)
class OpeningRow:
    """One cell of the chart: the deployment and the opening it gives (SI)."""

    altitude: float
    """Deployment altitude above sea level [m]."""
    deploy_speed: float
    """Downward speed at deployment [m/s]."""
    opening: Opening

    def to_dict(self) -> dict[str, Any]:
        """The row as a plain dict (JSON-ready)."""
        return {"altitude": self.altitude, "deploy_speed": self.deploy_speed, **self.opening.to_dict()}


def opening_table(spec: Any, speeds: Sequence[float], altitudes: Sequence[float]) -> list[OpeningRow]:
    """The main canopy of ``spec`` (a :class:`~skydyn.spec.JumpSpec`) opened at every altitude [m,
    above sea level] and downward speed [m/s], altitude by altitude.

    Raises :class:`~skydyn.checks.ParameterError` when the jump has no main canopy or an altitude
    is not above the ground.
    """
    scenario = spec.to_scenario()
    main = scenario.canopy
    if main is None:
        raise ParameterError("openings: the jump has no main canopy (canopy = false)")
    canopy = dataclasses.replace(main, trigger=TimeTrigger(0.0), releases=None)
    rows = []
    for altitude in altitudes:
        if altitude <= scenario.ground_altitude:
            raise ParameterError(
                f"altitude = {altitude:g} m is not above the ground ({scenario.ground_altitude:g} m)"
            )
        for speed in speeds:
            jump = Scenario(
                jumper=scenario.jumper,
                canopies=(canopy,),
                exit_altitude=altitude,
                atmosphere=scenario.air,
                gravity=scenario.gravity,
                ground_altitude=scenario.ground_altitude,
                exit_speed=speed,
            )
            result = simulate(jump, dt=spec.dt, t_max=SIMULATED)
            found = openings(result)
            if found:
                rows.append(OpeningRow(altitude, speed, found[0]))
    return rows
