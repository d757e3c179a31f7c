"""FlySight 2 ``SENSOR.CSV``: the IMU, barometer and magnetometer, on the GNSS's clock.

The file (FlySight 2 firmware; the test data's README): ``$FLYS``, ``$VAR``, ``$COL``/``$UNIT``
lines naming each row type's columns, ``$DATA``, then rows tagged ``$IMU`` (time [s], wx, wy, wz
[deg/s], ax, ay, az [g], temperature), ``$BARO`` (time, pressure [Pa], temperature [°C]),
``$MAG`` (time, x, y, z [gauss], temperature), ``$TIME`` (time, GPS time of week [s], GPS week)
and others, against the sensor clock. The ``$TIME`` rows tie the sensor clock to UTC: UTC = the
GPS epoch (1980-01-06) + week · 604 800 s + time of week, with no leap-second term because the
firmware sets the receiver's time pulse to UTC (FLIGHT-REFERENCE §4); a straight line fitted
to them maps every sensor time to UTC (the clock's drift included).

Rows are parsed per tag with :func:`numpy.loadtxt` (vectorised; no pandas).
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..checks import ParameterError
from .flysight import Track

__all__ = ["Sensors", "read_sensors"]

GPS_EPOCH = _dt.datetime(1980, 1, 6, tzinfo=_dt.UTC).timestamp()
"""1980-01-06 00:00 UTC in seconds since 1970 [s]."""


@dataclass(frozen=True, eq=False)
class Sensors:
    """A FlySight 2 sensor log, times in UTC seconds since 1970 [s].

    Attributes
    ----------
    imu_time : ndarray, shape (n,)
        IMU sample times [s UTC].
    gyro : ndarray, shape (n, 3)
        Angular rates wx, wy, wz [deg/s].
    accel : ndarray, shape (n, 3)
        Specific force ax, ay, az [g].
    baro_time, pressure, baro_temperature : ndarray
        Barometer times [s UTC], pressure [Pa] and temperature [°C].
    mag_time : ndarray
        Magnetometer times [s UTC].
    mag : ndarray, shape (m, 3)
        Magnetic field [gauss].
    clock_offset, clock_rate : float
        UTC = clock_offset + clock_rate · sensor time [s, s/s].
    clock_residual : float
        Largest misfit of the ``$TIME`` rows to that line [s].
    """

    imu_time: NDArray[np.float64]
    gyro: NDArray[np.float64]
    accel: NDArray[np.float64]
    baro_time: NDArray[np.float64]
    pressure: NDArray[np.float64]
    baro_temperature: NDArray[np.float64]
    mag_time: NDArray[np.float64]
    mag: NDArray[np.float64]
    clock_offset: float
    clock_rate: float
    clock_residual: float

    @property
    def specific_force(self) -> NDArray[np.float64]:
        """Magnitude of the IMU's specific force [g] (1 at rest, 0 in a vacuum fall)."""
        return np.asarray(np.linalg.norm(self.accel, axis=1))

    def on_track_clock(self, times: NDArray[np.float64], track: Track) -> NDArray[np.float64]:
        """UTC times [s] as seconds on a track's clock (from its first fix) [s]."""
        return times - track.start_utc.timestamp()


def _rows(lines: list[str], tag: str, count: int, source: str) -> NDArray[np.float64]:
    """The numeric columns 1..count of the rows starting with ``tag``, shape (k, count)."""
    chosen = [line for line in lines if line.startswith(tag)]
    if not chosen:
        return np.empty((0, count))
    try:
        return np.loadtxt(chosen, delimiter=",", usecols=range(1, count + 1), ndmin=2)
    except ValueError as error:
        raise ParameterError(f"{source}: a {tag} row is not numbers: {error}") from None


def read_sensors(path: str | Path) -> Sensors:
    """Read a FlySight 2 ``SENSOR.CSV`` and map its clock to UTC.

    Raises
    ------
    skydyn.checks.ParameterError
        For a file that is not a FlySight 2 sensor log, or one without ``$TIME`` rows.
    """
    path = Path(path)
    text = path.read_bytes().decode("utf-8", errors="replace")
    lines = text.splitlines()
    if not lines or not lines[0].startswith("$FLYS"):
        first = lines[0][:40] if lines else ""
        raise ParameterError(f"{path.name} line 1: {first!r} is not a FlySight 2 file; expected '$FLYS,1'")
    clock = _rows(lines, "$TIME,", 3, path.name)
    if len(clock) < 2:
        raise ParameterError(
            f"{path.name} line 1: fewer than two $TIME rows; the sensor clock cannot be tied to UTC"
        )
    utc = GPS_EPOCH + clock[:, 2] * 604800.0 + clock[:, 1]
    rate, offset = np.polyfit(clock[:, 0], utc, 1)
    residual = float(np.max(np.abs(offset + rate * clock[:, 0] - utc)))
    imu = _rows(lines, "$IMU,", 7, path.name)
    baro = _rows(lines, "$BARO,", 3, path.name)
    mag = _rows(lines, "$MAG,", 4, path.name)

    def utc_of(sensor_time: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.asarray(offset + rate * sensor_time)

    return Sensors(
        imu_time=utc_of(imu[:, 0]),
        gyro=imu[:, 1:4],
        accel=imu[:, 4:7],
        baro_time=utc_of(baro[:, 0]),
        pressure=baro[:, 1],
        baro_temperature=baro[:, 2],
        mag_time=utc_of(mag[:, 0]),
        mag=mag[:, 1:4],
        clock_offset=float(offset),
        clock_rate=float(rate),
        clock_residual=residual,
    )
