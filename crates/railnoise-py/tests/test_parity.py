"""The Python functions give the command line's numbers: for every shipped scenario, the
tables the native layer returns are the command's files byte for byte (every number to the
last digit written), and the DataFrames hold exactly the numbers of those files."""

import csv
import io
import json

import pandas as pd
import pytest

import railnoise
from railnoise import _railnoise as native

from conftest import REPO, SCENARIOS


def cli_files(out):
    """The command's CSV and JSON files by name (its plots left out)."""
    return {p.name: p.read_bytes() for p in sorted(out.iterdir()) if p.suffix in (".csv", ".json")}


def assert_same(code, stderr, out, call):
    """Either both fail with the same message (ScenarioError for exit code 1), or both
    succeed with the same files."""
    if code != 0:
        error = {1: railnoise.ScenarioError, 2: railnoise.ComputationError}[code]
        with pytest.raises(error) as raised:
            call()
        assert stderr.strip().splitlines()[-1] == f"error: {raised.value}".splitlines()[-1]
        assert f"error: {raised.value}" in stderr
        return None
    files = dict(call())
    assert files == cli_files(out)
    return files


def scenario_arg(path):
    return railnoise.Scenario.from_toml(path)._arg()


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_run_writes_the_cli_files(path, run_cli):
    code, stderr, out = run_cli("run", str(path), "--history", "full")
    files = assert_same(code, stderr, out, lambda: native.run(scenario_arg(path), "full"))
    if files is None:
        return
    result = railnoise.run(path)
    assert result.summary == json.loads(files["summary.json"])
    assert_frame_is_file(result.history, files["time_history.csv"])
    assert_frame_is_file(result.force_spectrum, files["force_spectrum.csv"])
    assert_frame_is_file(result.equivalent_roughness, files["equivalent_roughness.csv"])


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_track_writes_the_cli_files(path, run_cli):
    code, stderr, out = run_cli("track", str(path))
    files = assert_same(code, stderr, out, lambda: native.track(scenario_arg(path)))
    if files is not None:
        result = railnoise.track(path)
        assert_frame_is_file(result.receptance, files["track_receptance.csv"])
        assert result.fit == json.loads(files["track_fit.json"])


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_wheel_modes_writes_the_cli_files(path, run_cli):
    code, stderr, out = run_cli("wheel-modes", str(path))
    files = assert_same(code, stderr, out, lambda: native.wheel_modes(scenario_arg(path)))
    if files is not None:
        result = railnoise.wheel_modes(path)
        assert_frame_is_file(result.modes, files["modes.csv"])
        assert result.modal_data == json.loads(files["modes.json"])


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_hybrid_check_writes_the_cli_files(path, run_cli):
    code, stderr, out = run_cli("hybrid-check", str(path))
    call = lambda: native.hybrid_check(scenario_arg(path), False, False)  # noqa: E731
    files = assert_same(code, stderr, out, call)
    if files is not None:
        assert_frame_is_file(railnoise.hybrid_check(path, progress=False), files["hybrid.csv"])


def test_the_built_in_cases_are_the_cli_defaults(run_cli):
    for command, call in [
        ("run", lambda: native.run(None, "decimated")),
        ("track", lambda: native.track(None)),
        ("hybrid-check", lambda: native.hybrid_check(None, False, False)),
    ]:
        code, stderr, out = run_cli(command)
        assert code == 0, stderr
        assert dict(call()) == cli_files(out), command


def test_sweep_writes_the_cli_files(run_cli):
    path = str(REPO / "scenarios" / "flats-fig13.toml")
    code, stderr, out = run_cli("sweep", path, "--speeds-kmh", "20:200:60", "--loads-kn", "50,100")
    assert code == 0, stderr
    speeds, loads = [20, 80, 140, 200], [50, 100]
    files = dict(native.sweep(scenario_arg(path), speeds, loads, False))
    assert files == cli_files(out)
    tables = railnoise.sweep_tables(path, speeds, loads, progress=False)
    assert_frame_is_file(tables["sweep.csv"], files["sweep.csv"])
    assert_frame_is_file(tables["sweep_bands.csv"], files["sweep_bands.csv"])
    assert len(tables["sweep.csv"]) == 4 * 2 * 4
    pd.testing.assert_frame_equal(railnoise.sweep(path, speeds, loads, progress=False), tables["sweep.csv"])


def assert_frame_is_file(frame, data):
    """Every cell of the DataFrame is the file's: text cells equal, numbers equal to the float
    of the text written (parsed here by Python itself, not by pandas), empty cells missing."""
    rows = list(csv.reader(io.StringIO(data.decode())))
    assert list(frame.columns) == rows[0]
    assert len(frame) == len(rows) - 1
    for column, name in enumerate(rows[0]):
        values = frame[name].tolist()
        for row, text in zip(rows[1:], values):
            cell = row[column]
            if cell == "":
                assert pd.isna(text), (name, cell)
            elif isinstance(text, str):
                assert text == cell, (name, cell)
            else:
                assert float(text) == float(cell), (name, cell, text)
