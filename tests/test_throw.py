"""The forward throw against a real log: a head-down speed jump's air-relative horizontal speed.

The FlySight 2 log in ``tests/data/flysight/fs2-speed-with-sensors`` (BSD-3, see its README) exits
at 53.5 m/s of air-relative horizontal speed (the wind taken as the mean ground velocity from
+15 s to 5 s before deployment, 5.4 m/s). The model's vertical drag area is fitted to the log's
vertical speed over the first 20 s; its horizontal drag ratio to the horizontal speed at +2, +5
and +10 s. A head-down jumper falls head first but shows the air ahead his whole side: the fitted
ratio is about 3.3, and the isotropic point mass (ratio 1) keeps a third more of the throw.
"""

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from skydyn import Jumper, Scenario, simulate
from skydyn.logs.events import find_events
from skydyn.logs.flysight import read_track
from skydyn.models.flight import Aircraft
from skydyn.models.wind import WindProfile, wind_report

LOG = Path(__file__).parent / "data" / "flysight" / "fs2-speed-with-sensors" / "TRACK.CSV"
TIMES = np.array([2.0, 5.0, 10.0, 15.0, 20.0])


@pytest.fixture(scope="module")
def throw():
    track = read_track(LOG)
    events = find_events(track)
    t = track.time - events.exit_time
    late = (t > 15.0) & (track.time < events.deploy_time - 5.0)
    wind_east, wind_north = track.velE[late].mean(), track.velN[late].mean()
    k = [int(np.argmin(abs(t - s))) for s in (0.0, *TIMES)]
    east, north = track.velE[k] - wind_east, track.velN[k] - wind_north
    measured_horizontal = np.hypot(east, north)
    start = k[0]

    def model(drag_area, ratio):
        scenario = Scenario(
            jumper=Jumper(mass=80.0, drag_coefficient=drag_area, area=1.0, horizontal_drag_ratio=ratio),
            canopies=(),
            exit_altitude=float(track.hMSL[start]),
            ground_altitude=float(events.ground_elevation),
            exit_speed=max(float(track.velD[start]), 0.0),
            aircraft=Aircraft(
                float(measured_horizontal[0]), float(np.degrees(np.arctan2(east[0], north[0])) % 360.0)
            ),
            wind=WindProfile.constant(*wind_report(wind_east, wind_north)),
        )
        r = simulate(scenario, t_max=25.0)
        horizontal = np.hypot(r.east_speed - wind_east, r.north_speed - wind_north)
        return np.interp(TIMES, r.time, r.speed), np.interp(TIMES, r.time, horizontal)

    vertical = track.velD[k[1:]]
    drag_area = minimize_scalar(
        lambda c: np.sum((model(c, 1.0)[0] - vertical) ** 2), bounds=(0.02, 1.0), method="bounded"
    ).x
    ratio = minimize_scalar(
        lambda r: np.sum((model(drag_area, r)[1][:3] - measured_horizontal[1:4]) ** 2),
        bounds=(0.1, 5.0),
        method="bounded",
    ).x
    return {
        "measured": measured_horizontal,
        "drag_area": drag_area,
        "ratio": ratio,
        "fitted": model(drag_area, ratio)[1],
        "isotropic": model(drag_area, 1.0)[1],
        "vertical": (model(drag_area, ratio)[0], vertical),
    }


def test_a_head_down_jumper_throws_as_a_point_mass_with_three_times_the_drag_sideways(throw):
    measured, fitted = throw["measured"], throw["fitted"]
    assert measured[0] == pytest.approx(53.5, abs=0.1)  # exit, m/s through the air
    assert throw["drag_area"] == pytest.approx(0.068, abs=0.005)  # head-down, 80 kg assumed
    assert 3.0 < throw["ratio"] < 3.6
    # Within 1.5 m/s at +2, +5 and +10 s (the fitted points); the log slows less after +10 s,
    # as the wind estimate and the jumper's own drift blur it.
    np.testing.assert_allclose(fitted[:3], measured[1:4], atol=1.5)
    # The isotropic point mass is off by a third at +10 s.
    assert throw["isotropic"][2] > 1.3 * measured[3]
    speed, logged = throw["vertical"]
    np.testing.assert_allclose(speed[1:], logged[1:], rtol=0.06)
