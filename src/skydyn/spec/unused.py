"""Inputs that do nothing in some jumps, such as a drogue's trigger without a drogue."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from ..checks import ParameterError
from .fields import FIELDS

if TYPE_CHECKING:
    from .jump import JumpSpec

__all__ = ["check_used"]

_MAIN = (
    "canopy_area",
    "wing_loading",
    "canopy_cd",
    "deploy_altitude",
    "line_stretch",
    "inflation",
    "tau",
    "logistic_midpoint",
    "logistic_rate",
    "canopy_type",
    "reefed_fraction",
    "disreef_time",
    "canopy_max_speed",
    "main_malfunction",
    "malfunction_drag_fraction",
    "cutaway_altitude",
    "canopy_polar",
    "turn_rate",
    "canopy_preset",  # not a field: a canopy preset the user named
)
_DROGUE = (
    "drogue_cd",
    "drogue_deploy_time",
    "drogue_deploy_altitude",
    "drogue_deploy_speed",
    "drogue_line_stretch",
    "drogue_tau",
    "drogue_inflation",
    "release_drogue",
)
_RESERVE = (
    "reserve_cd",
    "aad_altitude",
    "aad_speed",
    "reserve_line_stretch",
    "reserve_inflation",
    "cutaway_altitude",
)


def _without(name: str) -> str:
    f = FIELDS[name]
    return f"give its {f.key} too ({f.option}, or [{f.section}] {f.key})"


#: Inputs that do nothing in some jumps: (the inputs, whether they are unused, the input that
#: makes them so, why). See :func:`check_used`.
_UNUSED: tuple[tuple[tuple[str, ...], Any, str, str], ...] = (
    (_MAIN, lambda s: not s.canopy, "canopy", "with {cause}: no main canopy is carried"),
    (_DROGUE, lambda s: s.drogue_area is None, "drogue_area", "without a drogue: " + "{without}"),
    (_RESERVE, lambda s: s.reserve_area is None, "reserve_area", "without a reserve: " + "{without}"),
    (
        ("malfunction_drag_fraction", "cutaway_altitude"),
        lambda s: s.main_malfunction == "none",
        "main_malfunction",
        "with {cause}: the main opens normally, so there is nothing to cut away; give the "
        "malfunction too (--main-malfunction total|streamer|partial, or [canopy] malfunction)",
    ),
    (
        ("aad_altitude", "aad_speed"),
        lambda s: s.cuts_away(),
        "cutaway_altitude",
        "with {cause}: the jumper deploys the reserve by hand at the cutaway altitude, not the AAD",
    ),
    (
        ("tau",),
        lambda s: s.inflation != "exponential",
        "inflation",
        "with {cause}: tau is the time constant of inflation = 'exponential'",
    ),
    (
        ("canopy_type", "reefed_fraction", "disreef_time"),
        lambda s: s.inflation != "filling",
        "inflation",
        "with {cause}: it shapes inflation = 'filling' only",
    ),
    (
        ("logistic_midpoint", "logistic_rate"),
        lambda s: s.inflation != "logistic",
        "inflation",
        "with {cause}: it shapes inflation = 'logistic' only",
    ),
    (
        ("atmosphere_table",),
        lambda s: s.atmosphere != "table",
        "atmosphere",
        "with {cause}: the profile is read for model = 'table' only",
    ),
    (
        ("constant_density",),
        lambda s: s.atmosphere != "constant",
        "atmosphere",
        "with {cause}: the density is used for model = 'constant' only",
    ),
    (
        ("gravity_surface", "planet_radius"),
        lambda s: not (isinstance(s.gravity, str) and s.gravity.strip().lower() == "inverse-square"),
        "gravity",
        "with {cause}: they shape gravity = 'inverse-square' only",
    ),
    (
        ("canopy_lift_coefficient", "canopy_polar", "pilot_drag_area", "line_drag_area"),
        lambda s: s.canopy_kind != "ram-air",
        "canopy_kind",
        "with {cause}: it shapes a ram-air main only (--canopy-kind ram-air, or [canopy] kind)",
    ),
    (
        ("canopy_cd",),
        lambda s: s.canopy_kind == "ram-air" and s.main_malfunction == "none",
        "canopy_kind",
        "with {cause}: a ram-air main's drag is its polar's at its lift coefficient, with the "
        "pilot's and the lines' (give canopy_lift_coefficient, pilot_drag_area, line_drag_area)",
    ),
    (
        ("steering", "canopy_heading", "bank", "pattern_downwind", "pattern_base", "pattern_final"),
        lambda s: s.canopy_kind != "ram-air" and s.jumper_lift_coefficient == 0.0,
        "canopy_kind",
        "with {cause}: only a body with lift is steered (--canopy-kind ram-air)",
    ),
    (
        ("freefall_heading", "freefall_plan"),
        lambda s: s.jumper_lift_coefficient == 0.0,
        "jumper_lift_coefficient",
        "with {cause}: only a jumper with lift flies a heading in freefall (--jumper-lift-coefficient, "
        "or --jumper wingsuit)",
    ),
    (
        ("turn_rate",),
        lambda s: s.canopy_kind != "ram-air",
        "canopy_kind",
        "with {cause}: a turn rate sets the bank of a ram-air main, from its steady glide "
        "(--canopy-kind ram-air)",
    ),
    (
        ("canopy_heading",),
        lambda s: s.steering != "heading",
        "steering",
        "with {cause}: the canopy holds a heading for steering = 'heading' only",
    ),
    (
        ("pattern_downwind", "pattern_base", "pattern_final", "pattern_hand"),
        lambda s: s.steering != "pattern",
        "steering",
        "with {cause}: the pattern's legs are flown for steering = 'pattern' only",
    ),
    (
        ("horizontal_drag_ratio", "jump_run"),
        lambda s: (
            s.aircraft_speed == 0.0
            and s.wind_speed in (None, 0.0)
            and s.wind_table is None
            and s.winds_aloft is None
            and s.canopy_kind != "ram-air"
            and s.jumper_lift_coefficient == 0.0
        ),
        "aircraft_speed",
        "with {cause}: the jump moves only vertically (no wind, no aircraft speed, no lift); give "
        "--aircraft-speed or a wind",
    ),
    (
        ("wind_scale", "wind_veer"),
        lambda s: s.wind_speed is None and s.wind_table is None and s.winds_aloft is None,
        "wind_speed",
        "without a wind: give one (--wind, --wind-table, or --winds-aloft and --wind-station)",
    ),
    (
        ("forecast_temperatures",),
        lambda s: s.winds_aloft is None,
        "winds_aloft",
        "without a winds-aloft bulletin: " + "{without}",
    ),
    (
        ("temperature_offset",),
        lambda s: s.atmosphere in ("constant", "table"),
        "atmosphere",
        "with {cause}: only the standard atmospheres (us1976, nasa-glenn) take a temperature offset",
    ),
)


def check_used(spec: JumpSpec, layers: Sequence[Mapping[str, str]]) -> None:
    """Raise if an input the user gave has no effect on ``spec`` (a drogue's trigger without a drogue).

    ``layers`` are the inputs given, each field -> the input as typed, in the order they apply
    (the file, then the command line). An input is not blamed when a later layer made it unused
    (``--no-canopy`` on the command line over a file's canopy is a choice, not a slip).
    """

    def last(name: str) -> int:
        return max((k for k, layer in enumerate(layers) if name in layer), default=-1)

    for names, unused, cause, why in _UNUSED:
        if not unused(spec):
            continue
        for name in names:
            where = last(name)
            if where < 0 or where < last(cause):
                continue
            cause_label = (
                layers[last(cause)][cause] if last(cause) >= 0 else f"{cause} = {getattr(spec, cause)!r}"
            )
            reason = why.format(cause=cause_label, without=_without(cause) if cause in FIELDS else "")
            raise ParameterError(f"{layers[where][name]} has no effect {reason}")
