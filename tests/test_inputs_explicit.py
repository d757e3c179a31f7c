"""What a jumper types is what is simulated: explicit values beat presets, studies vary the jump."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from skydyn.cli import build_parser, main
from skydyn.cli.options import spec_from_args
from skydyn.io.scenario_file import parse_scenario
from skydyn.models.bodies import Jumper
from skydyn.presets import CANOPIES, JUMPERS, JUMPS
from skydyn.spec import FIELDS, JumpSpec
from skydyn.studies.sweep import run_sweep

POUND = 0.45359237
MPH = 0.44704


def cli_spec(*argv: str) -> JumpSpec:
    """The spec ``skydyn simulate ARGV`` would simulate (parsed, not run)."""
    args = build_parser().parse_args(["simulate", *argv])
    return spec_from_args(args)[0]


def main_canopy(scenario):
    return next(c for c in scenario.canopies if c.name == "main")


def test_a_drag_area_beats_the_jumpers_preset_fall_rate():
    jumper = cli_spec("--jumper", "belly", "--drag-area", "0.3").to_scenario().jumper
    assert jumper.drag_area == 0.3
    assert jumper.mass == pytest.approx(190 * POUND)  # the rest of the preset stays


def test_a_drag_coefficient_beats_the_jumpers_preset_fall_rate():
    jumper = cli_spec("--jumper", "belly", "--cd", "0.5").to_scenario().jumper
    assert jumper.drag_coefficient == 0.5
    assert jumper.area == FIELDS["area"].default


def test_the_command_line_drag_area_is_the_one_simulated(capsys):
    def max_speed(*argv: str) -> float:
        assert main(["simulate", *argv, "--json"]) == 0
        return json.loads(capsys.readouterr().out)["max_speed"]

    with_preset = max_speed("--jumper", "belly", "--drag-area", "0.3")
    without = max_speed("--mass", "190lb", "--drag-area", "0.3")
    assert with_preset == without
    assert with_preset != max_speed("--jumper", "belly")


def test_a_files_own_key_beats_its_sections_preset():
    document = {"jumper": {"preset": "belly", "drag_area": 0.3}}
    assert parse_scenario(document).spec().to_scenario().jumper.drag_area == 0.3
    document = {"jumper": {"preset": "belly", "cd": 0.5}}
    assert parse_scenario(document).spec().to_scenario().jumper.drag_coefficient == 0.5


def test_a_jumper_preset_replaces_the_jump_presets_fall_rate():
    spec = parse_scenario({"jump": {"preset": "fun-jump"}, "jumper": {"preset": "paper"}}).spec()
    assert spec.terminal_speed is None
    assert spec.to_scenario().jumper.drag_area == pytest.approx(0.7)
    assert cli_spec("--preset", "fun-jump", "--jumper", "paper").to_scenario().jumper.drag_area == 0.7


def test_a_wing_loading_or_an_area_typed_beats_the_presets_other():
    spec = cli_spec("--preset", "fun-jump", "--canopy-area", "20")
    assert main_canopy(spec.to_scenario()).area == 20.0
    spec = cli_spec("--canopy", "t10", "--wing-loading", "4")
    scenario = spec.to_scenario()
    assert scenario.jumper.mass / main_canopy(scenario).area == pytest.approx(4.0, rel=1e-15)


def test_an_option_over_a_file_replaces_the_files_alternative(tmp_path):
    path = tmp_path / "jump.toml"
    path.write_text('[jumper]\nterminal_speed = "120 mph"\n[canopy]\nwing_loading = 5\n')
    scenario = cli_spec(str(path), "--drag-area", "0.4", "--canopy-area", "30").to_scenario()
    assert scenario.jumper.drag_area == 0.4
    assert main_canopy(scenario).area == 30.0


def test_a_sweep_of_the_drag_area_varies_the_jump_under_a_preset(capsys):
    status = main(["sweep", "--jumper", "belly", "--vary", "drag_area=0.3,0.5,0.7", "--json"])
    assert status == 0
    rows = json.loads(capsys.readouterr().out)
    speeds = [row["max_speed"] for row in rows]
    assert len(set(speeds)) == 3 and speeds == sorted(speeds, reverse=True)
    result = run_sweep(cli_spec("--jumper", "belly"), {"drag_area": [0.3, 0.5]})
    assert [case.spec.to_scenario().jumper.drag_area for case in result.cases] == [0.3, 0.5]


def test_replace_clears_the_alternatives_it_replaces():
    belly = JumpSpec(mass=86.0, terminal_speed=53.6, wing_loading=4.0)
    assert belly.replace(drag_area=0.3).to_scenario().jumper.drag_area == 0.3
    assert belly.replace(cd=0.9).to_scenario().jumper.drag_area == pytest.approx(0.9 * 0.7)
    assert main_canopy(belly.replace(canopy_area=21.0).to_scenario()).area == 21.0


def test_a_monte_carlo_on_the_drag_area_of_the_fun_jump_varies_the_outcome():
    pytest.importorskip("numba")
    from skydyn.studies.montecarlo import Distribution, run_montecarlo

    base = cli_spec("--preset", "fun-jump")
    study = run_montecarlo(base, [Distribution.uniform("drag_area", 0.3, 0.7)], 64, 1, workers=1)
    rows = {p.percent: p.value for p in study.percentiles["max_speed"]}
    assert rows[5.0] * 1.05 < rows[50.0] < rows[95.0] / 1.05  # before: every percentile identical
    drawn = study.samples["input.drag_area"]
    faster = study.samples["max_speed"][drawn.argmin()]
    assert faster == max(study.samples["max_speed"])


# --- the property: every explicitly given parameter appears unchanged in the scenario -----------

#: Valid values of the parameters the property types, with how to read each back from the scenario.
_VALUES = {
    "exit_altitude": st.floats(3000.0, 6000.0),
    "deploy_altitude": st.floats(700.0, 1500.0),
    "mass": st.floats(50.0, 150.0),
    "canopy_cd": st.floats(0.5, 2.0),
    "line_stretch": st.floats(0.0, 2.0),
    "tau": st.floats(0.1, 2.0),
    "vertical_exit_speed": st.floats(0.0, 40.0),
}
_FALL_RATE = st.sampled_from([(), ("terminal_speed",), ("drag_area",), ("cd",), ("area",), ("cd", "area")])
_CANOPY_SIZE = st.sampled_from([(), ("canopy_area",), ("wing_loading",)])
_FALL_VALUES = {
    "terminal_speed": st.floats(40.0, 90.0),
    "drag_area": st.floats(0.2, 1.0),
    "cd": st.floats(0.5, 1.5),
    "area": st.floats(0.3, 1.0),
    "canopy_area": st.floats(10.0, 300.0),
    "wing_loading": st.floats(2.0, 15.0),
}


def _read_back(scenario, name: str) -> float:
    main = main_canopy(scenario)
    jumper = scenario.jumper
    return {
        "exit_altitude": lambda: scenario.exit_altitude,
        "deploy_altitude": lambda: main.deploy_altitude,
        "mass": lambda: jumper.mass,
        "canopy_cd": lambda: main.drag_coefficient,
        "line_stretch": lambda: main.line_stretch_time,
        "tau": lambda: main.inflation.tau,
        "vertical_exit_speed": lambda: scenario.exit_speed,
        "drag_area": lambda: jumper.drag_area,
        "cd": lambda: jumper.drag_coefficient,
        "area": lambda: jumper.area,
        "canopy_area": lambda: main.area,
        "terminal_speed": lambda: jumper.terminal_speed(),
        "wing_loading": lambda: jumper.mass / main.area,
    }[name]()


@st.composite
def _inputs(draw):
    presets = {
        "jump": draw(st.none() | st.sampled_from(list(JUMPS))),
        "jumper": draw(st.none() | st.sampled_from(list(JUMPERS))),
        "canopy": draw(st.none() | st.sampled_from(list(CANOPIES))),
    }
    names = draw(st.lists(st.sampled_from(list(_VALUES)), unique=True))
    explicit = {name: draw(_VALUES[name]) for name in names}
    for name in (*draw(_FALL_RATE), *draw(_CANOPY_SIZE)):
        explicit[name] = draw(_FALL_VALUES[name])
    return presets, explicit, draw(st.booleans())


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_inputs())
def test_every_explicit_parameter_is_the_one_simulated(inputs):
    presets, explicit, on_the_command_line = inputs
    # tau shapes the exponential law only: a preset with a filling-time opening makes it unused.
    chosen = [CANOPIES.get(presets["canopy"] or ""), JUMPS.get(presets["jump"] or "")]
    assume("tau" not in explicit or not any(p and "inflation" in p.values for p in chosen))
    if on_the_command_line:
        argv = [
            *(
                f"--{group if group != 'jump' else 'preset'}={name}"
                for group, name in presets.items()
                if name
            ),
            *(f"{FIELDS[name].option}={value!r}" for name, value in explicit.items()),
        ]
        spec = cli_spec(*argv)
    else:
        document: dict = {}
        for group, name in presets.items():
            if name:
                document.setdefault(group, {})["preset"] = name
        for name, value in explicit.items():
            document.setdefault(FIELDS[name].section, {})[FIELDS[name].key] = value
        spec = parse_scenario(document).spec()
    scenario = spec.to_scenario()
    for name, value in explicit.items():
        if name in ("terminal_speed", "wing_loading"):  # derived through the mass: to round-off
            assert _read_back(scenario, name) == pytest.approx(value, rel=1e-12), name
        else:
            assert _read_back(scenario, name) == value, name
    if "mass" not in explicit and presets["jumper"] is None and presets["jump"] is None:
        assert scenario.jumper.mass == FIELDS["mass"].default
    if "terminal_speed" in explicit:
        expected = Jumper.from_terminal_speed(scenario.jumper.mass, explicit["terminal_speed"])
        assert scenario.jumper.drag_area == pytest.approx(expected.drag_area, rel=1e-12)
