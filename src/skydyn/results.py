"""The result of a simulated jump: time series, events and a summary, with CSV and JSON export."""

from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from .constants import FOOT, STANDARD_GRAVITY
from .core import layout as L
from .io.files import atomic_write
from .summary import Summary, summary_from_row

if TYPE_CHECKING:
    from .openings import Opening
    from .scenario import Deployment, Scenario

__all__ = ["STANDARD_GRAVITY", "EventHit", "JumpResult", "Summary"]

#: Time-series columns: name -> unit.
SERIES_UNITS = {
    "time": "s",
    "altitude": "m",
    "height": "m",
    "speed": "m/s",
    "acceleration": "m/s^2",
    "acceleration_g": "g",
    "density": "kg/m^3",
    "mach": "1",
    "dynamic_pressure": "Pa",
    "drag_area": "m^2",
    "inflation": "1",
    "east": "m",
    "north": "m",
    "east_speed": "m/s",
    "north_speed": "m/s",
    "airspeed": "m/s",
    "load_factor": "1",
    "phase": "",
}


#: Pa in one pound-force per square foot: 0.45359237 kg * 9.80665 m/s^2 / 0.3048^2 m^2 (exact).
POUND_FORCE_PER_SQUARE_FOOT = 0.45359237 * 9.80665 / 0.3048**2

#: The physical dimension of the columns converted for other unit systems.
_COLUMN_DIMENSIONS = {
    "altitude": "length",
    "height": "length",
    "speed": "speed",
    "density": "density",
    "drag_area": "area",
    "east": "length",
    "north": "length",
    "east_speed": "speed",
    "north_speed": "speed",
    "airspeed": "speed",
}


@dataclass(frozen=True)
class EventHit:
    """A located event: its name, time [s] and state (altitude [m], downward speed [m/s], then for a
    jump with horizontal motion east, north [m] and the ground velocity east, north [m/s])."""

    name: str
    time: float
    state: tuple[float, ...]


@dataclass(frozen=True, eq=False)
class JumpResult:
    """A simulated jump.

    Attributes
    ----------
    scenario : Scenario
        The simulated jump.
    method : str
        Integration method.
    dt : float
        RK4 step [s] (unused by DOP853).
    time, altitude, height, speed, acceleration, acceleration_g, density, mach, dynamic_pressure, \
drag_area, inflation : ndarray, shape (n,)
        Time series at the output points, in the units of :data:`SERIES_UNITS`;
        ``altitude`` above sea level, ``height`` above the ground.
        ``inflation`` is the canopies' drag area as a fraction of their full
        total (the inflated fraction f for one canopy).
    phase : ndarray of str, shape (n,)
        ``freefall``, ``line_stretch`` or ``canopy`` at each point.
    east, north, east_speed, north_speed, airspeed : ndarray, shape (n,)
        Horizontal position [m] and ground velocity [m/s] (constant without horizontal
        motion), and the speed through the air [m/s].
    load_factor : ndarray, shape (n,)
        The aerodynamic force (drag and lift) over the weight at standard gravity [-].
    events : list of EventHit
        Located events in time order (``deploy``, ``max_speed``, ``ground``).
    deployments : list of Deployment
        Each canopy's deployment.
    summary : Summary
        The summary numbers.
    """

    scenario: Scenario
    method: str
    dt: float
    time: NDArray[np.float64]
    altitude: NDArray[np.float64]
    speed: NDArray[np.float64]
    acceleration: NDArray[np.float64]
    density: NDArray[np.float64]
    mach: NDArray[np.float64]
    drag_area: NDArray[np.float64]
    inflation: NDArray[np.float64]
    phase: NDArray[np.str_]
    east: NDArray[np.float64]
    north: NDArray[np.float64]
    east_speed: NDArray[np.float64]
    north_speed: NDArray[np.float64]
    load_factor: NDArray[np.float64]
    events: list[EventHit]
    deployments: list[Deployment]
    summary: Summary

    def __str__(self) -> str:
        """The summary as text: what ``skydyn simulate`` prints (SI)."""
        from .summary_text import summary_text

        return summary_text(self)

    def __repr__(self) -> str:
        s = self.summary
        impact = "not landed" if s.impact_speed is None else f"impact {s.impact_speed:.2f} m/s"
        return (
            f"<JumpResult {self.method}, {len(self.time)} points, exit "
            f"{self.scenario.exit_altitude:g} m, max speed {s.max_speed:.2f} m/s, {impact}, "
            f"status {s.status!r}>"
        )

    def to_pandas(self) -> Any:
        """The time series as a pandas DataFrame indexed by time [s]; columns as :data:`SERIES_UNITS`.

        The units are in ``DataFrame.attrs["units"]``. Needs pandas, which skydyn does not depend on.
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError(
                "JumpResult.to_pandas() needs pandas, which is not installed: pip install pandas "
                "(or use result.series(), a dict of numpy arrays)"
            ) from None
        frame = pd.DataFrame(self.series()).set_index("time")
        frame.attrs["units"] = dict(SERIES_UNITS)
        return frame

    @property
    def acceleration_g(self) -> NDArray[np.float64]:
        """Downward acceleration in g [9.80665 m/s^2]."""
        return self.acceleration / STANDARD_GRAVITY

    @property
    def height(self) -> NDArray[np.float64]:
        """Height above the ground [m]."""
        return self.altitude - self.scenario.ground_altitude

    @property
    def wind(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(east, north) [m/s]: the wind at each output point."""
        wind = self.scenario.wind
        levels = np.asarray(wind.altitudes)
        return (
            np.interp(self.altitude, levels, np.asarray(wind.east)),
            np.interp(self.altitude, levels, np.asarray(wind.north)),
        )

    @property
    def airspeed(self) -> NDArray[np.float64]:
        """Speed through the air [m/s] (|speed| without horizontal motion)."""
        if not self.scenario.horizontal:
            return np.abs(self.speed)
        wind_east, wind_north = self.wind
        return np.sqrt(
            (self.east_speed - wind_east) ** 2 + (self.north_speed - wind_north) ** 2 + self.speed**2
        )

    @property
    def ground_speed(self) -> NDArray[np.float64]:
        """Horizontal speed over the ground [m/s]."""
        return np.hypot(self.east_speed, self.north_speed)

    @property
    def dynamic_pressure(self) -> NDArray[np.float64]:
        """Dynamic pressure rho V^2 / 2 [Pa], V the airspeed."""
        return 0.5 * self.density * self.airspeed**2

    def series(self) -> dict[str, NDArray[Any]]:
        """The time series as a dict of equal-length arrays, keyed as :data:`SERIES_UNITS`."""
        return {name: getattr(self, name) for name in SERIES_UNITS}

    def csv_text(self, system: str = "si") -> str:
        """The time series as CSV: a header row ``name [unit]``, then one row per point.

        ``system="imperial"`` writes lengths in ft, speeds in mph, accelerations
        in ft/s^2, areas in ft^2, densities in lb/ft^3 and the dynamic pressure in lbf/ft^2 (psf).
        """
        from .io.units import convert_si, unit_label

        columns = self.series()
        units = dict(SERIES_UNITS)
        if system != "si":
            for name, dimension in _COLUMN_DIMENSIONS.items():
                columns[name] = convert_si(columns[name], dimension, system)
                units[name] = unit_label(dimension, system)
            columns["acceleration"] = columns["acceleration"] / FOOT
            units["acceleration"] = "ft/s^2"
            # Dynamic pressure in lb/ft^2 (psf), the unit aerodynamic loads are quoted in.
            columns["dynamic_pressure"] = self.dynamic_pressure / POUND_FORCE_PER_SQUARE_FOOT
            units["dynamic_pressure"] = "lbf/ft^2"
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow([f"{n} [{u}]" if u else n for n, u in units.items()])
        for i in range(len(self.time)):
            writer.writerow(
                [repr(float(columns[n][i])) if n != "phase" else columns[n][i] for n in SERIES_UNITS]
            )
        return buffer.getvalue()

    def to_csv(self, path: str | Path, system: str = "si") -> Path:
        """Write the time series to ``path`` as CSV (atomically), in ``system`` units; return the path."""
        return atomic_write(path, self.csv_text(system))

    def openings(self) -> list[Opening]:
        """The load of each canopy's opening: force, load factor, line-stretch speed and pressure."""
        from .openings import openings

        return openings(self)

    def to_dict(self) -> dict[str, Any]:
        """Summary, openings, deployments, events and time series as JSON-ready data."""
        return {
            "summary": self.summary.to_dict(),
            "openings": [opening.to_dict() for opening in self.openings()],
            "method": self.method,
            "dt": self.dt,
            "deployments": [
                {
                    "canopy": d.canopy.name,
                    "time": d.time,
                    "altitude": d.altitude,
                    "speed": d.speed,
                    "line_stretch_time": d.line_stretch_time,
                }
                for d in self.deployments
            ],
            "events": [
                {"name": e.name, "time": e.time, "altitude": e.state[0], "speed": e.state[1]}
                | ({"east": e.state[2], "north": e.state[3]} if len(e.state) > 2 else {})
                for e in self.events
            ],
            "units": SERIES_UNITS,
            "series": {n: v.tolist() for n, v in self.series().items()},
        }

    def to_json(self, path: str | Path) -> Path:
        """Write :meth:`to_dict` to ``path`` as JSON (atomically); return the path."""
        return atomic_write(path, json.dumps(self.to_dict(), indent=1) + "\n")


def result_from_core(
    scenario: Scenario,
    row: NDArray[np.float64],
    code: int,
    series: NDArray[np.float64],
    hits: NDArray[np.float64],
    deploys: NDArray[np.float64],
    *,
    method: str,
    dt: float,
) -> JumpResult:
    """A JumpResult from what the core recorded in series mode (:mod:`skydyn.core.layout`)."""
    from .scenario import Deployment

    n_state = L.N_STATE if scenario.horizontal else L.VERTICAL_STATE
    events = [
        EventHit(
            L.EVENT_NAMES[int(hit[L.H_KIND])],
            float(hit[L.H_TIME]),
            tuple(hit[L.H_STATE : L.H_STATE + n_state].tolist()),
        )
        for hit in hits
    ]
    events.sort(key=lambda e: e.time)
    deployments = [
        Deployment(
            scenario.canopies[int(d[L.D_CANOPY])],
            float(d[L.D_TIME]),
            float(d[L.D_ALTITUDE]),
            float(d[L.D_SPEED]),
            float(d[L.D_LINE_STRETCH]),
            float(d[L.D_EAST]),
            float(d[L.D_NORTH]),
        )
        for d in deploys
    ]
    return JumpResult(
        scenario=scenario,
        method=method,
        dt=dt,
        time=series[:, L.S_TIME].copy(),
        altitude=series[:, L.S_ALTITUDE].copy(),
        speed=series[:, L.S_SPEED].copy(),
        acceleration=series[:, L.S_ACCELERATION].copy(),
        density=series[:, L.S_DENSITY].copy(),
        mach=series[:, L.S_MACH].copy(),
        drag_area=series[:, L.S_DRAG_AREA].copy(),
        inflation=series[:, L.S_INFLATION].copy(),
        phase=np.asarray(L.PHASE_NAMES)[series[:, L.S_PHASE].astype(np.int64)],
        east=series[:, L.S_EAST].copy(),
        north=series[:, L.S_NORTH].copy(),
        east_speed=series[:, L.S_EAST_SPEED].copy(),
        north_speed=series[:, L.S_NORTH_SPEED].copy(),
        load_factor=series[:, L.S_LOAD_FACTOR].copy(),
        events=events,
        deployments=deployments,
        summary=summary_from_row(row, code),
    )
