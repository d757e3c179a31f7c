"""The valid range of each field, as the checks themselves state it."""

from __future__ import annotations

import functools
import math
import re
from typing import Any

from ..settings import check_settings
from .fields import FIELDS
from .jump import JumpSpec

__all__ = ["valid_range"]

#: What a field needs for its range to be checked: the part it belongs to, or the model it feeds.
_CONTEXT: dict[str, dict[str, Any]] = {
    "drogue": {"drogue_area": 1.0},
    "reserve": {"reserve_area": 20.0},
    "latitude": {"gravity": "wgs84"},
    "gravity_surface": {"gravity": "inverse-square"},
    "planet_radius": {"gravity": "inverse-square"},
    "constant_density": {"atmosphere": "constant"},
    "logistic_midpoint": {"inflation": "logistic"},
    "logistic_rate": {"inflation": "logistic"},
    "fill_factor": {"inflation": "filling"},
    "reefed_fraction": {"inflation": "filling", "canopy_type": "extended-skirt"},
    "disreef_time": {"inflation": "filling", "canopy_type": "extended-skirt", "reefed_fraction": 0.1},
    "wind_speed": {"wind_direction": 270.0},
    "wind_direction": {"wind_speed": 5.0},
    "wind_scale": {"wind_speed": 5.0, "wind_direction": 270.0},
    "wind_veer": {"wind_speed": 5.0, "wind_direction": 270.0},
    "canopy_lift_coefficient": {"canopy_kind": "ram-air"},
    "pilot_drag_area": {"canopy_kind": "ram-air"},
    "line_drag_area": {"canopy_kind": "ram-air"},
    "turn_rate": {"canopy_kind": "ram-air"},
}
_RANGE = re.compile(r"the valid range [\[(][^\])]*[\])](?: [^\s;:,]+)?")


@functools.cache
def valid_range(name: str, sign: float = 1.0) -> str | None:
    """The valid range of field ``name`` as its check states it, or None where no check states one.

    Found by building the default jump with the field far out (``sign * 1e300``), so that the
    text is the one the checks themselves print:

    >>> valid_range("mass")
    'the valid range (0, 1000] kg'
    """
    spec_field = FIELDS[name]
    context = {**_CONTEXT.get(spec_field.section, {}), **_CONTEXT.get(name, {})}
    try:
        spec = JumpSpec(**context).replace(**{name: math.copysign(1e300, sign)})
        spec.to_scenario()
        check_settings(spec.method, spec.dt, spec.t_max)
    except (ValueError, OSError) as error:
        found = _RANGE.search(str(error))
        return found.group() if found else None
    return None
