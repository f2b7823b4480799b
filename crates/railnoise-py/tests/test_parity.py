"""The Python functions give the command line's numbers: for every shipped scenario, the
tables the native layer returns are the command's files byte for byte (every number to the
last digit written), and the DataFrames hold exactly the numbers of those files."""

import csv
import io
import json

import numpy as np
import pandas as pd
import pytest

import railnoise
from railnoise import _railnoise as native

from conftest import REPO, SCENARIOS


def cli_files(out):
    """The command's CSV and JSON files by name (its plots left out)."""
    return {p.name: p.read_bytes() for p in sorted(out.iterdir()) if p.suffix in (".csv", ".json")}


def assert_same(code, stderr, out, call):
    """Either both fail with the same message (ScenarioError for exit code 1, ComputationError
    for 2), or both succeed with the same files, returned with their tables as the package
    reads them (DataFrames and dictionaries), each checked against its file."""
    if code != 0:
        error = {1: railnoise.ScenarioError, 2: railnoise.ComputationError}[code]
        with pytest.raises(error) as raised:
            call()
        assert f"error: {raised.value}" in stderr
        return None
    files = dict(call())
    assert files == cli_files(out)
    tables = railnoise._tables(files.items())
    for name, table in tables.items():
        if name.endswith(".csv"):
            assert_frame_is_file(table, files[name])
        else:
            assert table == json.loads(files[name])
    return tables


def scenario_arg(path):
    return railnoise.Scenario.from_toml(path)._arg()


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_run_writes_the_cli_files(path, run_cli):
    code, stderr, out = run_cli("run", str(path), "--history", "full")
    assert_same(code, stderr, out, lambda: native.run(scenario_arg(path), "full"))


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_track_writes_the_cli_files(path, run_cli):
    code, stderr, out = run_cli("track", str(path))
    assert_same(code, stderr, out, lambda: native.track(scenario_arg(path)))


def distinct_wheels():
    """The shipped scenarios with a wheel of their own: the modal wheel and the radius decide
    the finite-element model, and most scenarios share the preset (a second solve of the
    same wheel would test nothing new)."""
    seen, paths = set(), []
    for path in SCENARIOS:
        data = railnoise.Scenario.from_toml(path).to_dict()
        key = json.dumps([data.get("modal_wheel"), data.get("wheel", {}).get("radius_m")])
        if key not in seen:
            seen.add(key)
            paths.append(path)
    return paths


@pytest.mark.parametrize("path", distinct_wheels(), ids=lambda p: p.stem)
def test_wheel_modes_writes_the_cli_files(path, run_cli):
    code, stderr, out = run_cli("wheel-modes", str(path))
    assert_same(code, stderr, out, lambda: native.wheel_modes(scenario_arg(path)))


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_hybrid_check_writes_the_cli_files(path, run_cli):
    code, stderr, out = run_cli("hybrid-check", str(path))
    assert_same(code, stderr, out, lambda: native.hybrid_check(scenario_arg(path), False, False))


@pytest.mark.parametrize(
    "command, call",
    [
        (["run"], lambda: native.run(None, "decimated")),
        (["track"], lambda: native.track(None)),
        (["hybrid-check"], lambda: native.hybrid_check(None, False, False)),
    ],
    ids=lambda v: v[0] if isinstance(v, list) else "",
)
def test_the_built_in_cases_are_the_cli_defaults(command, call, run_cli):
    code, stderr, out = run_cli(*command)
    assert code == 0, stderr
    assert_same(code, stderr, out, call)


def test_the_public_functions_return_those_tables():
    path = REPO / "scenarios" / "two-flats.toml"
    files = dict(native.run(scenario_arg(path), "full"))
    result = railnoise.run(path)
    assert result.summary == json.loads(files["summary.json"])
    assert_frame_is_file(result.history, files["time_history.csv"])
    assert_frame_is_file(result.force_spectrum, files["force_spectrum.csv"])
    assert_frame_is_file(result.equivalent_roughness, files["equivalent_roughness.csv"])
    assert railnoise.run(path, history="none").history is None
    decimated = railnoise.run(path, speed_kmh=5, history="decimated").history
    assert 0 < len(decimated) <= 50_001
    track = railnoise.track(path)
    assert_frame_is_file(track.receptance, dict(native.track(scenario_arg(path)))["track_receptance.csv"])
    assert track.fit["poles"]
    hybrid = railnoise.hybrid_check(path, progress=False)
    assert_frame_is_file(hybrid, dict(native.hybrid_check(scenario_arg(path), False, False))["hybrid.csv"])


def test_wheel_modes_returns_the_cli_tables(run_cli):
    # The preset wheel of the built-in case, through the public function.
    code, stderr, out = run_cli("wheel-modes")
    assert code == 0, stderr
    result = railnoise.wheel_modes()
    assert_frame_is_file(result.modes, (out / "modes.csv").read_bytes())
    assert result.modal_data == json.loads((out / "modes.json").read_bytes())
    assert_frame_is_file(result.receptance, (out / "modal_wheel_receptance.csv").read_bytes())


def test_sweep_writes_the_cli_files(run_cli):
    path = str(REPO / "scenarios" / "flats-fig13.toml")
    code, stderr, out = run_cli("sweep", path, "--speeds-kmh", "20:200:60", "--loads-kn", "50,100")
    assert code == 0, stderr
    speeds, loads = [20, 80, 140, 200], [50, 100]
    assert_same(code, stderr, out, lambda: native.sweep(scenario_arg(path), speeds, loads, False))
    tables = railnoise.sweep_tables(path, speeds, loads, progress=False)
    files = cli_files(out)
    assert_frame_is_file(tables["sweep.csv"], files["sweep.csv"])
    assert_frame_is_file(tables["sweep_bands.csv"], files["sweep_bands.csv"])
    assert len(tables["sweep.csv"]) == 4 * 2 * 4
    pd.testing.assert_frame_equal(railnoise.sweep(path, speeds, loads, progress=False), tables["sweep.csv"])
    pd.testing.assert_frame_equal(
        railnoise.sweep_bands(path, speeds, loads, progress=False), tables["sweep_bands.csv"]
    )


def assert_frame_is_file(frame, data):
    """Every cell of the DataFrame is the file's: text cells equal, numbers equal to the float
    of the text written (parsed by numpy's correctly rounded conversion, not by pandas), empty
    cells missing."""
    rows = list(csv.reader(io.StringIO(data.decode())))
    assert list(frame.columns) == rows[0]
    assert len(frame) == len(rows) - 1
    cells = np.array(rows[1:], dtype=object).reshape(len(rows) - 1, len(rows[0]))
    for column, name in enumerate(rows[0]):
        written = cells[:, column].astype(str)
        values = frame[name]
        empty = written == ""
        assert (values[empty].isna()).all(), name
        if values.dtype == object or pd.api.types.is_string_dtype(values):
            assert (values[~empty].astype(str).to_numpy() == written[~empty]).all(), name
        else:
            expected = written[~empty].astype(float)
            assert np.array_equal(values[~empty].to_numpy(dtype=float), expected), name
