"""The README's Python example runs and its printed claims hold."""

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def python_blocks():
    return re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)


def test_readme_python_example_runs(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    (block,) = python_blocks()
    exec(compile(block, str(README), "exec"), {})
    out = capsys.readouterr().out
    assert re.match(r"max \d+\.\d m/s, opening \d+\.\d g, lands at \d\.\d\d m/s after \d+ s", out)
    assert (tmp_path / "jump.csv").exists() and (tmp_path / "jump.json").exists()


def test_readme_table_matches_the_simulation(paper_results):
    text = README.read_text()
    for (_exit_altitude, _area), result in paper_results.items():
        s = result.summary
        assert f"{s.max_speed:.4f} m/s" in text
        assert f"{s.impact_speed:.4f} m/s" in text
        assert f"{s.landing_time:.2f} s" in text
        assert f"{s.peak_deceleration_g:.2f} g" in text


def _console_blocks():
    """Each ``$ skydyn ...`` line of the README's console blocks with the lines it printed."""
    for block in re.findall(r"```console\n(.*?)```", README.read_text(), flags=re.S):
        command, printed = None, []
        for line in block.splitlines():
            if line.startswith("$ "):
                if command:
                    yield command, printed
                command, printed = line[2:].split("  #")[0].strip(), []
            elif line.strip():
                printed.append(line)
        if command:
            yield command, printed


def test_the_readme_shows_what_the_fun_jump_and_the_errors_print(tmp_path, monkeypatch, capsys):
    """The fun jump and the bad-input examples, run as written: every line shown is printed."""
    import shlex

    from skydyn.cli import main
    from skydyn.examples import example

    monkeypatch.chdir(tmp_path)
    checked = 0
    for command, printed in _console_blocks():
        argv = shlex.split(command)[1:]
        if argv[:2] == ["example", "fun-jump"]:
            (tmp_path / "jump.toml").write_text(example("fun-jump"))
            continue
        if not (
            argv[:2] == ["simulate", "jump.toml"]
            or argv
            in (
                ["simulate", "--mass", "5m"],
                ["simulate", "--deploy-altitude", "6000"],
                ["simulate", "--dt", "0.5"],
            )
        ):
            continue
        main(argv)
        captured = capsys.readouterr()
        shown = captured.out + captured.err
        for line in printed:
            assert line.rstrip() in shown, (command, line)
        checked += 1
    assert checked == 4
