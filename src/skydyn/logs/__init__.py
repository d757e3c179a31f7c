"""Real jumps: FlySight logs read, their events found, the jumper's numbers fitted.

- :mod:`~skydyn.logs.flysight`: FlySight 1 and 2 tracks → :class:`Track`;
- :mod:`~skydyn.logs.sensors`: FlySight 2 ``SENSOR.CSV`` on the GNSS clock;
- :mod:`~skydyn.logs.frames`: east-north-up coordinates on WGS-84;
- :mod:`~skydyn.logs.events`: exit, deployment, opening, landing, the ground;
- :mod:`~skydyn.logs.fits`: drag areas, per fix and by segment, with uncertainties;
- :mod:`~skydyn.logs.wind`: wind from canopy turns, the canopy's trim flight;
- :mod:`~skydyn.logs.scoring`: the speed skydiving score;
- :mod:`~skydyn.logs.report`: a jump's summary and the scenario file reproducing it;
- :mod:`~skydyn.logs.synthetic`: a simulated jump written as a noisy FlySight log.
"""

from .events import JumpEvents, find_events
from .fits import DragFit, drag_area_per_fix, fit_drag_area, fit_segments
from .flysight import Track, read_track, track_from_text
from .report import LogAnalysis, analyse_log, scenario_toml
from .scoring import SpeedScore, speed_score
from .sensors import Sensors, read_sensors
from .synthetic import flysight_text, write_flysight
from .wind import CanopyPolar, WindFit, canopy_polar, estimate_wind

__all__ = [
    "CanopyPolar",
    "DragFit",
    "JumpEvents",
    "LogAnalysis",
    "Sensors",
    "SpeedScore",
    "Track",
    "WindFit",
    "analyse_log",
    "canopy_polar",
    "drag_area_per_fix",
    "estimate_wind",
    "find_events",
    "fit_drag_area",
    "fit_segments",
    "flysight_text",
    "read_sensors",
    "read_track",
    "scenario_toml",
    "speed_score",
    "track_from_text",
    "write_flysight",
]
