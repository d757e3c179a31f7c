"""A simulated jump written as a FlySight log, with GPS-like noise: the closed loop's input.

The vertical motion is a skydyn :class:`~skydyn.JumpResult` (altitude and downward speed), the
horizontal one the jump's own ground track when it moves horizontally, plus a constant ground
velocity (a drift with the wind); a few seconds in the aircraft
before the exit (level, at the exit altitude) and on the ground after the landing frame the jump,
as in a real log. The noise, drawn from a seeded :class:`numpy.random.Generator`: white noise of
standard deviation ``speed_noise`` on each velocity component (a u-blox receiver's Doppler
velocities are nearly white at 5–10 Hz), and a first-order Gauss–Markov process (correlation time
10 s) of standard deviation ``height_noise`` on the height and ``position_noise`` on north and
east. The accuracy columns are written as those standard deviations (``sAcc = speed_noise``,
``vAcc = height_noise``, ``hAcc = position_noise``), as a receiver reports its own.
"""

from __future__ import annotations

import datetime as _dt
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..checks import check_range
from ..io.files import atomic_write
from ..results import JumpResult
from .frames import geodetic_from_enu

__all__ = ["flysight_text", "write_flysight"]

_START = _dt.datetime(2026, 6, 1, 12, 0, 0, tzinfo=_dt.UTC)


def _gauss_markov(
    rng: np.random.Generator, n: int, dt: float, sigma: float, tau: float = 10.0
) -> NDArray[np.float64]:
    phi = np.exp(-dt / tau)
    drive = rng.normal(0.0, sigma * np.sqrt(1.0 - phi * phi), n)
    out = np.empty(n)
    out[0] = rng.normal(0.0, sigma)
    for i in range(1, n):
        out[i] = phi * out[i - 1] + drive[i]
    return out


def flysight_text(
    result: JumpResult,
    *,
    version: int = 1,
    rate: float | None = None,
    seed: int = 0,
    speed_noise: float = 0.3,
    height_noise: float = 1.5,
    position_noise: float = 2.0,
    ground_velocity: tuple[float, float] = (0.0, 0.0),
    latitude: float = 37.8351,
    longitude: float = -121.6328,
    before: float = 5.0,
    after: float = 20.0,
) -> str:
    """The text of a FlySight 1 CSV or FlySight 2 ``TRACK.CSV`` of a simulated jump.

    Parameters
    ----------
    result : JumpResult
        The simulated jump.
    version : {1, 2}
        FlySight 1 (default 5 Hz) or FlySight 2 (default 10 Hz).
    rate : float, optional
        Fixes per second [Hz], 1 to 25.
    seed : int
        Seed of the noise.
    speed_noise, height_noise, position_noise : float
        Standard deviations of the velocity [m/s], height [m] and horizontal position [m] noise.
    ground_velocity : (float, float)
        Constant north and east ground velocity [m/s], added to the jump's own.
    latitude, longitude : float
        Where the exit is [deg].
    before, after : float
        Seconds logged in the aircraft before the exit and on the ground after the landing [s].
    """
    check_range("version", version, 1, 2, "")
    rate = (5.0 if version == 1 else 10.0) if rate is None else check_range("rate", rate, 1.0, 25.0, "Hz")
    for name, value in (
        ("speed_noise", speed_noise),
        ("height_noise", height_noise),
        ("position_noise", position_noise),
    ):
        check_range(name, value, 0.0, 100.0, "m/s" if name == "speed_noise" else "m")
    rng = np.random.default_rng(seed)
    t = np.arange(-before, float(result.time[-1]) + after, 1.0 / rate)
    columns = _samples(result, t, rng, rate, (speed_noise, height_noise, position_noise), ground_velocity)
    lat, lon, _ = geodetic_from_enu(
        columns["east"], columns["north"], np.zeros(len(t)), latitude, longitude, 0.0
    )
    columns.update(lat=lat, lon=lon)
    stamps = [
        (_START + _dt.timedelta(seconds=float(x + before))).strftime("%Y-%m-%dT%H:%M:%S.%f")[:-3] + "Z"
        for x in t
    ]
    accuracy = f"{position_noise:.3f},{height_noise:.3f},{speed_noise:.3f}"
    return _fs1_text(stamps, columns, accuracy) if version == 1 else _fs2_text(stamps, columns, accuracy)


def _samples(
    result: JumpResult,
    t: NDArray[np.float64],
    rng: np.random.Generator,
    rate: float,
    noise: tuple[float, float, float],
    ground_velocity: tuple[float, float],
) -> dict[str, NDArray[np.float64]]:
    """Noisy height, velocity and east/north position at the fix times ``t`` (exit at 0)."""
    speed_noise, height_noise, position_noise = noise
    end = float(result.time[-1])
    n = len(t)
    down = np.interp(t, result.time, result.speed)
    down[(t < 0.0) | (t > end)] = 0.0
    v_north = np.where(t <= end, ground_velocity[0], 0.0)
    v_east = np.where(t <= end, ground_velocity[1], 0.0)
    north = np.cumsum(v_north) / rate + _gauss_markov(rng, n, 1.0 / rate, position_noise)
    east = np.cumsum(v_east) / rate + _gauss_markov(rng, n, 1.0 / rate, position_noise)
    if result.scenario.horizontal:  # the jump's own ground track, on top of any added drift
        flying = (t >= 0.0) & (t <= end)
        v_north = v_north + np.where(flying, np.interp(t, result.time, result.north_speed), 0.0)
        v_east = v_east + np.where(flying, np.interp(t, result.time, result.east_speed), 0.0)
        north = north + np.interp(t, result.time, result.north)
        east = east + np.interp(t, result.time, result.east)
    height = np.interp(t, result.time, result.altitude) + _gauss_markov(rng, n, 1.0 / rate, height_noise)
    velocity = np.stack([v_north, v_east, down]) + rng.normal(0.0, speed_noise, (3, n))
    return {
        "north": north,
        "east": east,
        "hMSL": height,
        "velN": velocity[0],
        "velE": velocity[1],
        "velD": velocity[2],
    }


def _fs1_text(stamps: list[str], c: dict[str, NDArray[np.float64]], accuracy: str) -> str:
    lines = [
        "time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,heading,cAcc,gpsFix,numSV",
        ",(deg),(deg),(m),(m/s),(m/s),(m/s),(m),(m),(m/s),(deg),(deg),,",
    ]
    heading = np.degrees(np.arctan2(c["velE"], c["velN"])) % 360.0
    for i, stamp in enumerate(stamps):
        lines.append(
            f"{stamp},{c['lat'][i]:.7f},{c['lon'][i]:.7f},{c['hMSL'][i]:.3f},{c['velN'][i]:.2f},"
            f"{c['velE'][i]:.2f},{c['velD'][i]:.2f},{accuracy},{heading[i]:.5f},1.00000,3,12"
        )
    return "\r\n".join(lines) + "\r\n"  # FlySight 1 writes DOS line ends


def _fs2_text(stamps: list[str], c: dict[str, NDArray[np.float64]], accuracy: str) -> str:
    lines = [
        "$FLYS,1",
        "$VAR,FIRMWARE_VER,skydyn-synthetic",
        "$COL,GNSS,time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,numSV",
        "$UNIT,GNSS,,deg,deg,m,m/s,m/s,m/s,m,m,m/s,",
        "$DATA",
    ]
    for i, stamp in enumerate(stamps):
        lines.append(
            f"$GNSS,{stamp},{c['lat'][i]:.7f},{c['lon'][i]:.7f},{c['hMSL'][i]:.3f},{c['velN'][i]:.3f},"
            f"{c['velE'][i]:.3f},{c['velD'][i]:.3f},{accuracy},12"
        )
    return "\n".join(lines) + "\n"


def write_flysight(result: JumpResult, path: str | Path, **options: object) -> Path:
    """Write :func:`flysight_text` of a simulated jump to ``path`` (atomically); the options as there."""
    return atomic_write(path, flysight_text(result, **options))  # type: ignore[arg-type]
