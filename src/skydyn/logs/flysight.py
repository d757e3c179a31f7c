"""FlySight GNSS logs: FlySight 1 CSV and FlySight 2 ``TRACK.CSV`` read into a :class:`Track`.

Formats, from FlySight's own documentation (summarised in the test data's README):

- FlySight 1: a header line ``time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,heading,cAcc,gpsFix,numSV``,
  a units line, then one row per fix; ``time`` is ISO-8601 UTC, ``velD`` positive down.
- FlySight 2 ``TRACK.CSV``: ``$FLYS,1``, ``$VAR,...``, ``$COL,GNSS,...``, ``$UNIT,GNSS,...``,
  ``$DATA``, then ``$GNSS,...`` rows with the columns that ``$COL`` names.

What real files contain and how it is read: DOS line ends (read as text, any line end);
rows without a 3-D fix (FlySight 1 ``gpsFix`` below 3: dropped); a first timestamp with negative
milliseconds (``...:20.-002Z``: 19.998 s); gaps (kept: the times say where); rows that are not
numbers or have the wrong number of columns (dropped and counted in ``Track.skipped_rows``).
A file that is not a FlySight log raises :class:`~skydyn.checks.ParameterError` naming the file
and the line.
"""

from __future__ import annotations

import datetime as _dt
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..checks import ParameterError

__all__ = ["Track", "read_track", "track_from_text"]

FIELDS = ("lat", "lon", "hMSL", "velN", "velE", "velD", "hAcc", "vAcc", "sAcc", "numSV")
FS1_HEADER = "time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,heading,cAcc,gpsFix,numSV"
_TIME = re.compile(r"^(\d{4})-(\d\d)-(\d\d)T(\d\d):(\d\d):(\d\d)\.(-?)(\d+)Z$")


@dataclass(frozen=True, eq=False)
class Track:
    """A GNSS track: one row per fix, as numpy arrays of shape (n,).

    Attributes
    ----------
    time : ndarray
        Seconds since the first kept fix [s].
    start_utc : datetime.datetime
        UTC time of the first kept fix (timezone-aware).
    lat, lon : ndarray
        WGS-84 latitude and longitude [deg].
    hMSL : ndarray
        Height above mean sea level [m].
    velN, velE, velD : ndarray
        Velocity north, east and down [m/s].
    hAcc, vAcc : ndarray
        Horizontal and vertical position accuracy estimates [m].
    sAcc : ndarray
        Speed accuracy estimate [m/s].
    numSV : ndarray
        Satellites used in the fix.
    source : str
        The file read (or ``"<text>"``).
    version : int
        FlySight 1 or 2 (0 for a series not read from a FlySight file).
    skipped_rows : int
        Data rows dropped: no 3-D fix, a wrong number of columns or a value that is not a number.
    """

    time: NDArray[np.float64]
    start_utc: _dt.datetime
    lat: NDArray[np.float64]
    lon: NDArray[np.float64]
    hMSL: NDArray[np.float64]
    velN: NDArray[np.float64]
    velE: NDArray[np.float64]
    velD: NDArray[np.float64]
    hAcc: NDArray[np.float64]
    vAcc: NDArray[np.float64]
    sAcc: NDArray[np.float64]
    numSV: NDArray[np.float64]
    source: str = "<text>"
    version: int = 1
    skipped_rows: int = 0

    def __len__(self) -> int:
        return len(self.time)

    @property
    def ground_speed(self) -> NDArray[np.float64]:
        """Horizontal speed over the ground [m/s]."""
        return np.hypot(self.velN, self.velE)

    @property
    def rate(self) -> float:
        """The fix rate, from the median interval between fixes [Hz]."""
        return float(1.0 / np.median(np.diff(self.time))) if len(self) > 1 else float("nan")

    @property
    def unix_time(self) -> NDArray[np.float64]:
        """Seconds since 1970-01-01 UTC of each fix [s]."""
        return self.start_utc.timestamp() + self.time

    @classmethod
    def from_series(
        cls,
        time: NDArray[np.float64],
        height: NDArray[np.float64],
        down_speed: NDArray[np.float64],
        *,
        speed_accuracy: float = 0.5,
        height_accuracy: float = 2.0,
        source: str = "<series>",
    ) -> Track:
        """A track from any observed vertical series (a published speed-height curve, an altimeter's
        log): times [s], heights above sea level [m], downward speeds [m/s] and their accuracies
        [m/s, m]; the position is left at 0°, 0° and the horizontal velocity at zero.

        Raises
        ------
        skydyn.checks.ParameterError
            For series of different lengths, fewer than two points or times that do not increase.
        """
        t, h, v = (np.asarray(x, dtype=float) for x in (time, height, down_speed))
        if not (t.shape == h.shape == v.shape) or t.ndim != 1 or len(t) < 2:
            raise ParameterError(
                f"series = {len(t)} times, {len(h)} heights, {len(v)} speeds: give equal, 1-D lengths >= 2"
            )
        if np.any(np.diff(t) <= 0) or not np.all(np.isfinite(np.concatenate([t, h, v]))):
            raise ParameterError("series times must increase and every value be finite")
        zeros = np.zeros_like(t)
        return cls(
            time=t - t[0],
            start_utc=_dt.datetime(1970, 1, 1, tzinfo=_dt.UTC) + _dt.timedelta(seconds=float(t[0])),
            lat=zeros, lon=zeros.copy(), hMSL=h, velN=zeros.copy(), velE=zeros.copy(), velD=v,
            hAcc=zeros + height_accuracy, vAcc=zeros + height_accuracy, sAcc=zeros + speed_accuracy,
            numSV=zeros + 12.0, source=source, version=0,
        )  # fmt: skip

    def select(self, keep: NDArray[np.bool_]) -> Track:
        """The fixes where ``keep`` is true, times still counted from the same start."""
        arrays = {name: getattr(self, name)[keep] for name in (*FIELDS, "time")}
        return Track(
            start_utc=self.start_utc,
            source=self.source,
            version=self.version,
            skipped_rows=self.skipped_rows,
            **arrays,
        )


def read_track(path: str | Path) -> Track:
    """Read a FlySight 1 CSV or a FlySight 2 ``TRACK.CSV`` (the format is told from the first line).

    Parameters
    ----------
    path : str or Path
        The log file.

    Raises
    ------
    skydyn.checks.ParameterError
        For a file that is not a FlySight GNSS log, naming the file and the line.
    OSError
        When the file cannot be read.
    """
    path = Path(path)
    text = path.read_bytes().decode("utf-8", errors="replace")
    return track_from_text(text, path.name)


def track_from_text(text: str, source: str = "<text>") -> Track:
    """Parse the text of a FlySight 1 or FlySight 2 track (see :func:`read_track`)."""
    lines = text.splitlines()
    first = lines[0].strip().lstrip("\ufeff") if lines else ""
    if first.startswith("$FLYS"):
        return _read_fs2(lines, source)
    if first.startswith("time,lat,lon,hMSL"):
        return _read_fs1(lines, source)
    shown = first if len(first) <= 40 else first[:37] + "..."
    raise ParameterError(
        f"{source} line 1: {shown!r} is not a FlySight log; expected a FlySight 1 header "
        f"'time,lat,lon,hMSL,...' or FlySight 2 '$FLYS,1'"
    )


def _read_fs1(lines: list[str], source: str) -> Track:
    header = [name.strip() for name in lines[0].split(",")]
    missing = [name for name in ("time", *FIELDS) if name not in header]
    if missing:
        raise ParameterError(f"{source} line 1: FlySight 1 header lacks the columns {', '.join(missing)}")
    body = [line for line in lines[1:] if line.strip()]  # some files end lines with CR CR LF
    rows = [line.split(",") for line in body[1:]]
    columns = {name: header.index(name) for name in (*FIELDS, "time")}
    fix = header.index("gpsFix") if "gpsFix" in header else None
    return _build(rows, len(header), columns, fix, source, version=1, first_line=3)


def _read_fs2(lines: list[str], source: str) -> Track:
    header: list[str] | None = None
    data_at = None
    for number, line in enumerate(lines):
        if line.startswith("$COL,GNSS,"):
            header = ["$GNSS", *[name.strip() for name in line.split(",")[2:]]]
        elif line.startswith("$DATA"):
            data_at = number + 1
            break
    if header is None or data_at is None:
        what = "'$COL,GNSS,...' line (a SENSOR or EVENT file?)" if header is None else "'$DATA' line"
        raise ParameterError(f"{source} line 1: a FlySight 2 file without a {what}; not a track")
    missing = [name for name in ("time", *FIELDS) if name not in header]
    if missing:
        raise ParameterError(f"{source} line 1: FlySight 2 GNSS columns lack {', '.join(missing)}")
    rows = [line.split(",") for line in lines[data_at:] if line.startswith("$GNSS,")]
    columns = {name: header.index(name) for name in (*FIELDS, "time")}
    return _build(rows, len(header), columns, None, source, version=2, first_line=data_at + 1)


def _build(
    rows: list[list[str]],
    width: int,
    columns: dict[str, int],
    fix: int | None,
    source: str,
    *,
    version: int,
    first_line: int,
) -> Track:
    """The track from split rows: rows of the wrong width, without a fix or with non-numbers dropped."""
    shaped = [row for row in rows if len(row) == width]
    skipped = len(rows) - len(shaped)
    names = list(FIELDS)
    values = np.full((len(shaped), len(names)), np.nan)
    times = np.full(len(shaped), np.nan)
    for i, row in enumerate(shaped):
        try:
            values[i] = [float(row[columns[name]]) for name in names]
            times[i] = parse_utc(row[columns["time"]])
            if fix is not None and float(row[fix]) < 3:
                times[i] = np.nan  # no 3-D fix: a warm-up row
        except ValueError:
            times[i] = np.nan
    good = np.isfinite(times) & np.all(np.isfinite(values), axis=1)
    skipped += int(np.count_nonzero(~good))
    if not np.any(good):
        raise ParameterError(
            f"{source} line {first_line}: no row with a 3-D fix and numbers in every column; "
            "not a FlySight log with data"
        )
    times, values = times[good], values[good]
    order = np.argsort(times, kind="stable")
    times, values = times[order], values[order]
    unique = np.concatenate(([True], np.diff(times) > 0))  # a repeated timestamp keeps its first fix
    skipped += int(np.count_nonzero(~unique))
    times, values = times[unique], values[unique]
    start = _dt.datetime.fromtimestamp(times[0], tz=_dt.UTC)
    arrays = {name: np.ascontiguousarray(values[:, k]) for k, name in enumerate(names)}
    return Track(
        time=times - times[0],
        start_utc=start,
        source=source,
        version=version,
        skipped_rows=skipped,
        **arrays,
    )


def parse_utc(text: str) -> float:
    """Seconds since 1970-01-01 UTC of a FlySight timestamp [s].

    ``2019-05-25T16:35:32.19Z`` is 1558802132.19; ``...:20.-002Z`` (negative milliseconds, written
    by some FlySight 2 firmware in the first row) is 2 ms before ``...:20Z``.

    Raises
    ------
    ValueError
        For text that is not such a timestamp.
    """
    match = _TIME.match(text.strip())
    if match is None:
        raise ValueError(f"{text!r} is not a FlySight timestamp")
    year, month, day, hour, minute, second = (int(g) for g in match.groups()[:6])
    sign, digits = match.group(7), match.group(8)
    fraction = int(digits) / 10 ** len(digits)
    epoch = _dt.datetime(year, month, day, hour, minute, second, tzinfo=_dt.UTC).timestamp()
    return epoch - fraction if sign else epoch + fraction
