"""Properties of a jump that can be given in several ways: which way a layer of inputs chose."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..checks import ParameterError

__all__ = ["ALTERNATIVES", "REPLACED", "check_alternatives", "merge"]

#: Properties of a jump that can be given in several ways, each way a tuple of fields. A value for one
#: way replaces whatever an earlier layer (a preset, the file under the command line, the base of a
#: sweep) gave for the others, so that what is typed is what is simulated; two ways given together
#: are an error (:func:`check_alternatives`).
ALTERNATIVES: tuple[tuple[str, tuple[tuple[str, ...], ...]], ...] = (
    ("the freefall drag", (("terminal_speed",), ("drag_area",), ("cd", "area"))),
    ("the main canopy's size", (("wing_loading",), ("canopy_area",))),
    ("the main canopy's drag", (("canopy_cd",), ("canopy_kind",))),
    ("the turns' bank", (("bank",), ("turn_rate",))),
    (
        "the drogue's deployment",
        (("drogue_deploy_time",), ("drogue_deploy_altitude",), ("drogue_deploy_speed",)),
    ),
)
#: Each field -> the fields of the other ways of giving its property, which a value for it replaces.
REPLACED = {
    name: tuple(other for ways in group if name not in ways for other in ways)
    for _, group in ALTERNATIVES
    for ways in group
    for name in ways
}


def check_alternatives(given: Mapping[str, str]) -> None:
    """Raise if ``given`` (field -> the input as the user typed it) holds two ways of giving one property.

    >>> check_alternatives({"terminal_speed": "--terminal-speed 55", "drag_area": "--drag-area 0.3"})
    Traceback (most recent call last):
    ...
    skydyn.checks.ParameterError: --terminal-speed 55 and --drag-area 0.3 both give the freefall drag; \
give one of: terminal_speed, drag_area, or cd and area
    """
    for what, group in ALTERNATIVES:
        used = [ways for ways in group if any(name in given for name in ways)]
        if len(used) > 1:
            first = next(given[name] for name in used[0] if name in given)
            second = next(given[name] for name in used[1] if name in given)
            choices = [" and ".join(ways) for ways in group]
            listed = (
                ", ".join(choices[:-1]) + ", or " + choices[-1] if len(choices) > 2 else " or ".join(choices)
            )
            raise ParameterError(f"{first} and {second} both give {what}; give one of: {listed}")


def merge(values: Mapping[str, Any], changes: Mapping[str, Any]) -> dict[str, Any]:
    """``values`` updated with ``changes``, less the alternatives the changes replace.

    A layer of values (a preset, a file, the command line) given over another: a jumper preset's
    terminal speed under an explicit drag area is dropped, so that the drag area is simulated.
    """
    merged = {name: value for name, value in values.items() if not _replaced_by(name, changes)}
    merged.update(changes)
    return merged


def _replaced_by(name: str, changes: Mapping[str, Any]) -> bool:
    return name not in changes and any(other in changes for other in REPLACED.get(name, ()))
