"""The noise stage from Python gives the command line's files: `noise`, `noise_sweep`,
`radiation` and `cnossos_cases`."""

import json

import pandas as pd
import pytest

import railnoise
from railnoise import _railnoise as native

from conftest import REPO
from test_parity import assert_frame_is_file, assert_same, scenario_arg

FIG20 = REPO / "scenarios" / "noise-fig20.toml"
FIG21 = REPO / "scenarios" / "noise-fig21.toml"
CASES = REPO / "crates" / "railnoise" / "data" / "cnossos_rail_emission_cases_2015.csv"


def test_noise_gives_the_cli_numbers(run_cli):
    code, stderr, out = run_cli("noise", str(FIG20), "--speeds-kmh", "50,80", "--input", "x0")
    assert code == 0, stderr
    result = railnoise.noise(FIG20, [50, 80], input="x0", progress=False)
    assert_frame_is_file(result.levels, (out / "noise.csv").read_bytes())
    assert_frame_is_file(result.components, (out / "noise_components.csv").read_bytes())
    assert_frame_is_file(result.sensitivity, (out / "noise_sensitivity.csv").read_bytes())
    assert result.summary == json.loads((out / "noise_summary.json").read_bytes())
    assert result.cnossos is None
    assert sorted(result.levels["speed_kmh"].unique()) == [50, 80]


def test_noise_sweep_writes_the_cli_files(run_cli):
    args = ["--speeds-kmh", "40,120", "--loads-kn", "50", "--input", "x0"]
    code, stderr, out = run_cli("noise-sweep", str(FIG21), *args)
    call = lambda: native.noise_sweep(scenario_arg(FIG21), "40.0,120.0", "50.0", "x0", False)  # noqa: E731
    tables = assert_same(code, stderr, out, call)
    assert tables["noise_sweep.csv"]["source"].str.endswith("x0 input").any()


def test_radiation_writes_the_cli_files(run_cli):
    for scenario in (None, FIG20):
        args = ["radiation", "--skip-wheel"] + ([] if scenario is None else [str(scenario)])
        code, stderr, out = run_cli(*args)
        arg = None if scenario is None else scenario_arg(scenario)
        tables = assert_same(code, stderr, out, lambda: native.radiation(arg, True))
        assert set(tables) == {"rail_radiation.csv", "sleeper_radiation.csv"}
    result = railnoise.radiation(FIG20, skip_wheel=True)
    pd.testing.assert_frame_equal(result.rail, tables["rail_radiation.csv"], check_exact=True)
    assert result.wheel is None and result.wheel_table is None


def test_cnossos_cases_from_a_file_and_from_a_dataframe(run_cli):
    code, stderr, out = run_cli("cnossos", "--cases", str(CASES))
    assert code == 0, stderr
    from_file = railnoise.cnossos_cases(CASES)
    assert_frame_is_file(from_file, (out / "cnossos_cases.csv").read_bytes())
    frame = pd.read_csv(CASES, keep_default_na=False, dtype=str, comment="#")
    from_frame = railnoise.cnossos_cases(frame)
    # The workbook's own results come in with the inputs; the output's are computed.
    levels = [c for c in from_file.columns if c.startswith("lw_")]
    assert len(levels) == 9
    pd.testing.assert_frame_equal(from_frame[levels], from_file[levels], check_exact=True)


def test_wheel_and_cnossos_flat_write_the_cli_files(run_cli):
    code, stderr, out = run_cli("wheel", str(FIG20))
    tables = assert_same(code, stderr, out, lambda: native.wheel(scenario_arg(FIG20)))
    pd.testing.assert_frame_equal(railnoise.wheel_receptance(FIG20), tables["wheel_receptance.csv"])
    code, stderr, out = run_cli("cnossos-flat", "--speeds-kmh", "50,100", "--loads-kn", "50")
    tables = assert_same(code, stderr, out, lambda: native.cnossos_flat(None, "50.0,100.0", "50.0"))
    result = railnoise.cnossos_flat(None, [50, 100], [50])
    pd.testing.assert_frame_equal(result.levels, tables["cnossos_flat.csv"], check_exact=True)
    pd.testing.assert_frame_equal(result.roughness, tables["cnossos_flat_roughness.csv"], check_exact=True)


@pytest.mark.parametrize(
    "call",
    [
        lambda: railnoise.noise(FIG20, [80], input="loud", progress=False),
        lambda: railnoise.noise(FIG20, [-80], progress=False),
        lambda: railnoise.noise_sweep(FIG21, [80], ["x"], progress=False),
        lambda: railnoise.cnossos_cases(pd.DataFrame({"speed": [1]})),
        lambda: railnoise.cnossos_cases(REPO / "absent.csv"),
    ],
)
def test_bad_noise_input_raises_a_scenario_error(call):
    with pytest.raises(railnoise.ScenarioError):
        call()
