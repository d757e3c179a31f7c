"""The plan view beside a horizontal jump's panels: what it draws, in which units; vertical jumps
keep their three panels."""

from __future__ import annotations

import numpy as np
import pytest

from skydyn.constants import FOOT
from skydyn.plotting.jump import figure_jump
from skydyn.plotting.plan import WIND_HEIGHTS
from skydyn.spec import JumpSpec


@pytest.fixture(scope="module")
def windy():
    """A ram-air jump in a west wind of 8 m/s from an aircraft at 40 m/s, flying the pattern."""
    spec = JumpSpec(
        exit_altitude=3000.0,
        deploy_altitude=1000.0,
        wind_speed=8.0,
        wind_direction=270.0,
        aircraft_speed=40.0,
        canopy_kind="ram-air",
        steering="pattern",
    )
    return spec.simulate()


def _axes_by_title(figure):
    return {ax.get_title(): ax for ax in figure.axes}


def _line(ax, label):
    return next(line for line in ax.get_lines() if line.get_label() == label)


def test_a_vertical_jump_keeps_its_three_panels():
    figure = figure_jump(JumpSpec(exit_altitude=1500.0, deploy_altitude=800.0).simulate())
    assert len(figure.axes) == 3
    assert all("ground track" not in ax.get_title() for ax in figure.axes)


def test_a_windy_jump_gets_the_ground_track_with_equal_axes(windy):
    figure = figure_jump(windy)
    assert len(figure.axes) == 5  # altitude, speed, acceleration; the plan view and the winds
    plan = _axes_by_title(figure)["ground track (north up)"]
    assert plan.get_aspect() == 1.0
    s = windy.summary
    free, canopy = _line(plan, "freefall"), _line(plan, "under canopy")
    drawn_east = np.concatenate([np.asarray(free.get_xdata()), np.asarray(canopy.get_xdata())])
    assert np.nanmax(drawn_east) == pytest.approx(np.max(windy.east), abs=1e-9)
    assert _line(plan, "landing").get_xdata()[0] == pytest.approx(s.landing_east, abs=1e-9)
    assert _line(plan, "landing").get_ydata()[0] == pytest.approx(s.landing_north, abs=1e-9)
    assert _line(plan, "opening").get_xdata()[0] == pytest.approx(s.opening_east, abs=1e-9)
    assert tuple(_line(plan, "target").get_xydata()[0]) == (0.0, 0.0)
    assert tuple(_line(plan, "exit").get_xydata()[0]) == (windy.east[0], windy.north[0])


def test_the_plan_view_is_in_feet_with_imperial_units(windy):
    plan = _axes_by_title(figure_jump(windy, units="imperial"))["ground track (north up)"]
    assert _line(plan, "landing").get_xdata()[0] == pytest.approx(
        windy.summary.landing_east / FOOT, rel=1e-12
    )
    assert plan.get_xlabel() == "east [ft]"


def test_wind_arrows_point_downwind_at_heights_from_the_ground_to_the_exit(windy):
    winds = _axes_by_title(figure_jump(windy))["wind"]
    (arrows,) = winds.collections
    # a wind from 270° blows toward the east: +u, no v, 8 m/s at every height
    assert np.allclose(arrows.U, 8.0) and np.allclose(arrows.V, 0.0, atol=1e-12)
    heights = arrows.XY[:, 1]
    assert len(heights) == WIND_HEIGHTS
    assert heights[0] == 0.0 and heights[-1] == pytest.approx(3000.0)
    labels = [text.get_text() for text in winds.texts]
    assert labels[0] == "8.0 m/s\nfrom 270°"


def test_the_speed_panel_adds_the_ground_speed_and_airspeed(windy):
    figure = figure_jump(windy)
    speed_axes = figure.axes[1]
    ground = _line(speed_axes, "over the ground").get_ydata()
    assert np.allclose(ground, np.hypot(windy.east_speed, windy.north_speed))
    # under a steady canopy in a steady wind the ground speed is the airspeed's horizontal part
    # plus the wind, so it never exceeds airspeed + wind
    assert (
        np.max(ground[windy.phase == "canopy"])
        <= np.max(windy.airspeed[windy.phase == "canopy"]) + 8.0 + 1e-9
    )
