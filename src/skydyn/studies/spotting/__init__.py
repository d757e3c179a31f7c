"""Spotting: where each group on a load exits, opens and can still reach the target.

:func:`plan_spot` computes the plan (:mod:`.plan`); the group kinds and the load are in
:mod:`.groups`; each kind's flight relative to its exit in :mod:`.flights`. The method and its
assumptions are in docs/spotting.md.
"""

from __future__ import annotations

from .flights import KindFlight, fly_kinds
from .groups import GROUP_KINDS, Group, GroupKind, parse_load
from .plan import GroupSpot, SpotPlan, SpotWarning, plan_spot
from .separation import (
    GROUP_SEPARATION,
    LOW_RELATIVE_SPEED,
    MIN_RELATIVE_SPEED,
    SOLO_SEPARATION,
    exit_interval,
)

__all__ = [
    "GROUP_KINDS",
    "GROUP_SEPARATION",
    "LOW_RELATIVE_SPEED",
    "MIN_RELATIVE_SPEED",
    "SOLO_SEPARATION",
    "Group",
    "GroupKind",
    "GroupSpot",
    "KindFlight",
    "SpotPlan",
    "SpotWarning",
    "exit_interval",
    "fly_kinds",
    "parse_load",
    "plan_spot",
]
