"""Local east-north-up coordinates from WGS-84 latitude, longitude and height.

Geodetic coordinates go to Earth-centred Earth-fixed (ECEF) ones on the WGS-84 ellipsoid
(a = 6 378 137 m, f = 1/298.257223563; NIMA TR8350.2, 3rd ed., 2000, Table 3.1 and Eq. 4-14), and
ECEF differences are rotated into the tangent plane at the origin (the standard ENU rotation,
e.g. Hofmann-Wellenhof et al., *GNSS*, 2008, Eq. 2.57). Over a drop zone (a few km) this is
exact to the GNSS's own accuracy; heights are used as given (above mean sea level), which shifts
the origin along the normal by the geoid's undulation and changes nothing measurable here.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .events import JumpEvents
from .flysight import Track

__all__ = ["WGS84_A", "WGS84_F", "enu_from_geodetic", "geodetic_from_enu", "track_enu"]

WGS84_A = 6378137.0
"""WGS-84 semi-major axis [m] (NIMA TR8350.2, Table 3.1)."""
WGS84_F = 1.0 / 298.257223563
"""WGS-84 flattening (NIMA TR8350.2, Table 3.1)."""
_E2 = WGS84_F * (2.0 - WGS84_F)


def _ecef(lat: ArrayLike, lon: ArrayLike, height: ArrayLike) -> NDArray[np.float64]:
    phi, lam = np.radians(np.asarray(lat, float)), np.radians(np.asarray(lon, float))
    h = np.asarray(height, float)
    n = WGS84_A / np.sqrt(1.0 - _E2 * np.sin(phi) ** 2)
    return np.stack(
        [
            (n + h) * np.cos(phi) * np.cos(lam),
            (n + h) * np.cos(phi) * np.sin(lam),
            (n * (1.0 - _E2) + h) * np.sin(phi),
        ]
    )


def _rotation(lat0: float, lon0: float) -> NDArray[np.float64]:
    phi, lam = np.radians(lat0), np.radians(lon0)
    return np.array(
        [
            [-np.sin(lam), np.cos(lam), 0.0],
            [-np.sin(phi) * np.cos(lam), -np.sin(phi) * np.sin(lam), np.cos(phi)],
            [np.cos(phi) * np.cos(lam), np.cos(phi) * np.sin(lam), np.sin(phi)],
        ]
    )


def enu_from_geodetic(
    lat: ArrayLike, lon: ArrayLike, height: ArrayLike, lat0: float, lon0: float, height0: float = 0.0
) -> NDArray[np.float64]:
    """East, north and up of points relative to an origin, shape (3, n) [m].

    Parameters
    ----------
    lat, lon : array_like
        Latitude and longitude of the points [deg].
    height : array_like
        Their heights [m].
    lat0, lon0, height0 : float
        The origin (the landing point or a target) [deg, deg, m].

    Examples
    --------
    >>> east, north, up = enu_from_geodetic(37.001, -121.0, 10.0, 37.0, -121.0, 0.0)
    >>> round(float(north), 2), round(float(up), 2)
    (110.98, 10.0)
    """
    points = _ecef(lat, lon, height)
    origin = _ecef(lat0, lon0, height0).reshape((3,) + (1,) * (points.ndim - 1))
    delta = points - origin
    return np.asarray(np.tensordot(_rotation(lat0, lon0), delta, axes=1))


def geodetic_from_enu(
    east: ArrayLike, north: ArrayLike, up: ArrayLike, lat0: float, lon0: float, height0: float = 0.0
) -> NDArray[np.float64]:
    """Latitude [deg], longitude [deg] and height [m] of ENU points, shape (3, n).

    The inverse of :func:`enu_from_geodetic`; the latitude by fixed-point iteration
    (Heiskanen & Moritz, *Physical Geodesy*, 1967, Eq. 5-27), five steps: far under a millimetre.
    """
    local = np.stack([np.asarray(east, float), np.asarray(north, float), np.asarray(up, float)])
    flat = local.reshape(3, -1)
    xyz = _ecef(lat0, lon0, height0)[:, None] + _rotation(lat0, lon0).T @ flat
    x, y, z = xyz
    lon = np.arctan2(y, x)
    p = np.hypot(x, y)
    lat = np.arctan2(z, p * (1.0 - _E2))
    for _ in range(5):
        n = WGS84_A / np.sqrt(1.0 - _E2 * np.sin(lat) ** 2)
        height = p / np.cos(lat) - n
        lat = np.arctan2(z, p * (1.0 - _E2 * n / (n + height)))
    n = WGS84_A / np.sqrt(1.0 - _E2 * np.sin(lat) ** 2)
    height = p / np.cos(lat) - n
    out = np.stack([np.degrees(lat), np.degrees(lon), height])
    return out.reshape((3, *local.shape[1:]))


def track_enu(
    track: Track, events: JumpEvents | None = None, target: tuple[float, float, float] | None = None
) -> NDArray[np.float64]:
    """East, north and up of every fix [m], shape (3, n), around a target (latitude [deg],
    longitude [deg], height [m MSL]) or else the landing point (the fix at the landing, at the
    ground's elevation; the last fix without a landing).
    """
    if target is None:
        landing = (
            events.landing_time if events is not None and events.landing_time is not None else track.time[-1]
        )
        i = int(np.argmin(np.abs(track.time - landing)))
        ground = (
            events.ground_elevation
            if events is not None and events.ground_elevation is not None
            else track.hMSL[i]
        )
        target = (float(track.lat[i]), float(track.lon[i]), float(ground))
    return enu_from_geodetic(track.lat, track.lon, track.hMSL, *target)
