"""Result export: CSV with units in the header, JSON that round-trips, atomic files."""

import csv
import json

import numpy as np
import pytest

from skydyn import simulate
from skydyn.io.files import atomic_write
from skydyn.studies.paper import paper_scenario


@pytest.fixture(scope="module")
def result():
    return simulate(paper_scenario())


def test_csv_has_units_and_full_precision(result, tmp_path):
    path = result.to_csv(tmp_path / "jump.csv")
    with path.open() as stream:
        rows = list(csv.reader(stream))
    assert rows[0] == [
        "time [s]",
        "altitude [m]",
        "height [m]",
        "speed [m/s]",
        "acceleration [m/s^2]",
        "acceleration_g [g]",
        "density [kg/m^3]",
        "mach [1]",
        "dynamic_pressure [Pa]",
        "drag_area [m^2]",
        "inflation [1]",
        "east [m]",
        "north [m]",
        "east_speed [m/s]",
        "north_speed [m/s]",
        "airspeed [m/s]",
        "load_factor [1]",
        "phase",
    ]
    assert len(rows) == len(result.time) + 1
    last = rows[-1]
    assert float(last[1]) == result.altitude[-1] and float(last[3]) == result.speed[-1]
    assert last[-1] == "canopy"


def test_json_round_trip(result, tmp_path):
    data = json.loads(result.to_json(tmp_path / "jump.json").read_text())
    assert data["summary"] == result.summary.to_dict()
    np.testing.assert_array_equal(data["series"]["speed"], result.speed)
    assert data["deployments"][0]["altitude"] == pytest.approx(500.0, abs=1e-9)
    assert [e["name"] for e in data["events"]][-1] == "ground"


def test_acceleration_in_g_uses_standard_gravity(result):
    np.testing.assert_allclose(result.acceleration_g * 9.80665, result.acceleration, rtol=1e-15)
    assert result.acceleration_g[0] == pytest.approx(9.81 / 9.80665, rel=1e-12)  # at rest: only gravity


def test_atomic_write_leaves_no_partial_file(tmp_path):
    target = tmp_path / "out.txt"
    atomic_write(target, "old")

    with pytest.raises(TypeError):
        atomic_write(target, object())  # type: ignore[arg-type]
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.txt"]


def test_atomic_write_gives_ordinary_permissions(tmp_path):
    import os

    umask = os.umask(0o022)
    os.umask(umask)
    path = atomic_write(tmp_path / "f.txt", "x")
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask
