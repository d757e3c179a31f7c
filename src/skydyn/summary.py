"""The summary of a jump: what a jumper asks of it, with each number's unit, defined once.

:data:`SUMMARY_FIELDS` is the contract: every list of summary numbers derives from it — the
:class:`Summary` dataclass, the batch table's dtype (:data:`SUMMARY_DTYPE`), ``--json`` keys,
CSV headers, Monte Carlo units and the docs.

>>> SUMMARY_FIELDS["impact_speed"]
SummaryField(unit='m/s', dimension='speed', optional=True, label='impact speed')
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, NamedTuple

import numpy as np

from .core import layout as L

__all__ = ["SUMMARY_DTYPE", "SUMMARY_FIELDS", "Summary", "SummaryField", "summary_from_row"]


class SummaryField(NamedTuple):
    """A summary number's unit, physical dimension (for unit conversion), and whether it may be None."""

    unit: str
    dimension: str | None
    optional: bool
    label: str


#: Every summary number, in the order of :class:`Summary` (less ``status``).
SUMMARY_FIELDS: dict[str, SummaryField] = {
    "max_speed": SummaryField("m/s", "speed", False, "max speed"),
    "max_speed_time": SummaryField("s", "time", False, "time of max speed"),
    "max_speed_altitude": SummaryField("m", "length", False, "altitude of max speed"),
    "deploy_time": SummaryField("s", "time", True, "deployment time"),
    "deploy_altitude": SummaryField("m", "length", True, "deployment altitude"),
    "deploy_speed": SummaryField("m/s", "speed", True, "deployment speed"),
    "peak_deceleration_g": SummaryField("g", None, True, "peak opening deceleration"),
    "peak_deceleration_time": SummaryField("s", "time", True, "time of peak deceleration"),
    "impact_speed": SummaryField("m/s", "speed", True, "impact speed"),
    "landing_time": SummaryField("s", "time", True, "landing time"),
    "freefall_time": SummaryField("s", "time", False, "freefall time"),
    "canopy_time": SummaryField("s", "time", True, "canopy time"),
    "final_time": SummaryField("s", "time", False, "final time"),
    "final_altitude": SummaryField("m", "length", False, "final altitude"),
    "final_speed": SummaryField("m/s", "speed", False, "final speed"),
    "max_mach": SummaryField("1", None, False, "max Mach number"),
    "max_mach_time": SummaryField("s", "time", False, "time of max Mach number"),
    "mach1_time": SummaryField("s", "time", True, "time of Mach 1"),
    "mach1_altitude": SummaryField("m", "length", True, "altitude of Mach 1"),
    "supersonic_time": SummaryField("s", "time", False, "supersonic time"),
    "ground_altitude": SummaryField("m", "length", False, "ground elevation"),
    "final_east": SummaryField("m", "length", False, "final position east"),
    "final_north": SummaryField("m", "length", False, "final position north"),
    "opening_east": SummaryField("m", "length", True, "opening point east"),
    "opening_north": SummaryField("m", "length", True, "opening point north"),
    "landing_east": SummaryField("m", "length", True, "landing point east"),
    "landing_north": SummaryField("m", "length", True, "landing point north"),
    "freefall_drift": SummaryField("m", "length", False, "freefall drift"),
    "canopy_drift": SummaryField("m", "length", True, "canopy drift"),
    "landing_ground_speed": SummaryField("m/s", "speed", True, "landing ground speed"),
    "landing_vertical_speed": SummaryField("m/s", "speed", True, "landing vertical speed"),
    "landing_airspeed": SummaryField("m/s", "speed", True, "landing airspeed"),
}

#: The row of a batch's summary table: every summary number (NaN where the summary has None),
#: ``steps`` (RK4 steps taken), three numbers describing a failure, and ``status`` (a code of
#: :mod:`skydyn.core.layout`: 0 landed, 1 time limit, 2 and up a failure). 201 bytes a jump.
SUMMARY_DTYPE = np.dtype([(name, np.float64) for name in L.OUTPUT_FIELDS] + [("status", np.int8)])


@dataclass(frozen=True)
class Summary:
    """What a jumper asks of a jump. SI units; ``None`` where a quantity does not apply.

    Downward acceleration is positive; a deceleration is the opposite of the
    downward acceleration, in g (9.80665 m/s^2).
    """

    max_speed: float
    """Highest downward speed [m/s]."""
    max_speed_time: float
    """Time of the highest speed [s after exit]."""
    max_speed_altitude: float
    """Altitude at the highest speed [m]."""
    deploy_time: float | None
    """Time of the main canopy's deployment (the canopy named ``main``; without one, the first
    deployment) [s after exit]."""
    deploy_altitude: float | None
    """Altitude at deployment [m]."""
    deploy_speed: float | None
    """Downward speed at deployment [m/s] (the speed through the air at line stretch is in the
    openings report, ``JumpResult.openings()``)."""
    peak_deceleration_g: float | None
    """Peak vertical deceleration after deployment, the opening shock [g]; a jump with horizontal
    motion has its whole opening load in the openings report (the load factor)."""
    peak_deceleration_time: float | None
    """Time of the peak deceleration [s after exit]."""
    impact_speed: float | None
    """Speed at the ground [m/s]; None if the run hit the time limit."""
    landing_time: float | None
    """Time of landing [s after exit]; None if the run hit the time limit."""
    freefall_time: float
    """Time from exit to the main's deployment (or to the end of the run without one) [s];
    a fall under a drogue counts as freefall."""
    canopy_time: float | None
    """Time from the main's deployment to landing [s]."""
    final_time: float
    """Time at which the run ended [s]."""
    final_altitude: float
    """Altitude at which the run ended [m]."""
    final_speed: float
    """Speed at which the run ended [m/s]."""
    status: str
    """``"landed"`` or ``"time_limit"``."""
    max_mach: float
    """Highest Mach number [-]."""
    max_mach_time: float
    """Time of the highest Mach number [s after exit]."""
    mach1_time: float | None
    """Time the jumper first went supersonic [s after exit]; None if never."""
    mach1_altitude: float | None
    """Altitude at which the jumper first went supersonic [m]."""
    supersonic_time: float
    """Total time faster than sound [s]."""
    ground_altitude: float
    """Elevation of the ground above mean sea level [m]; every altitude here is above sea level."""
    final_east: float
    """Position east where the run ended [m] (from the point below exit, or in the target's frame
    when the scenario gives positions)."""
    final_north: float
    """Position north where the run ended [m]."""
    opening_east: float | None
    """Position east of the main's deployment (the first without a main) [m]."""
    opening_north: float | None
    """Position north of the main's deployment [m]."""
    landing_east: float | None
    """Position east of the landing [m]; None if the run hit the time limit."""
    landing_north: float | None
    """Position north of the landing [m]."""
    freefall_drift: float
    """Horizontal distance from exit to deployment (to the end of the run without one) [m]."""
    canopy_drift: float | None
    """Horizontal distance from deployment to the end of the run [m]."""
    landing_ground_speed: float | None
    """Horizontal speed over the ground at landing [m/s]."""
    landing_vertical_speed: float | None
    """Downward speed at landing [m/s] (the impact speed)."""
    landing_airspeed: float | None
    """Speed through the air at landing [m/s]."""

    def to_dict(self) -> dict[str, Any]:
        """The summary as a plain dict (JSON-ready)."""
        return asdict(self)


_COLUMNS = [L.OUTPUT_FIELDS.index(name) for name in SUMMARY_FIELDS]
_OPTIONAL = [field.optional for field in SUMMARY_FIELDS.values()]


def summary_from_row(row: Any, code: int) -> Summary:
    """The Summary of a core output row or a summary-table row (None where NaN is optional)."""
    if isinstance(row, np.void):
        numbers = [float(row[name]) for name in SUMMARY_FIELDS]
    else:
        every = row.tolist()  # Python floats, one conversion for the row
        numbers = [every[column] for column in _COLUMNS]
    values: dict[str, Any] = {
        name: None if optional and value != value else value  # NaN != NaN
        for name, optional, value in zip(SUMMARY_FIELDS, _OPTIONAL, numbers, strict=True)
    }
    return Summary(status=L.STATUS_NAMES[code], **values)
