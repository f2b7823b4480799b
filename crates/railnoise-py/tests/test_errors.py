"""Scenarios round-trip through dictionaries, and every error is a Python exception with the
command line's message and what it is about: never a panic, never a crash."""

import math

import pytest

import railnoise
from railnoise import ComputationError, Scenario, ScenarioError

from conftest import REPO, SCENARIOS


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_a_dictionary_round_trips(path):
    scenario = Scenario.from_toml(path)
    again = Scenario.from_dict(scenario.to_dict(), directory=scenario.directory)
    assert again == scenario
    assert again.to_dict() == scenario.to_dict()


def test_the_reference_round_trips_and_differs_from_another():
    reference = Scenario.reference()
    assert Scenario.from_dict(reference.to_dict()) == reference
    assert reference.replace(speed_kmh=120.0) != reference
    assert reference.replace(speed_kmh=120.0).to_dict()["speed_kmh"] == 120.0


def test_an_unknown_key_names_itself():
    with pytest.raises(ScenarioError) as raised:
        Scenario.from_dict({"speed_kmh": 80, "foo": 3})
    assert isinstance(raised.value, ValueError)
    assert raised.value.key == "foo"
    assert "unknown field `foo`" in str(raised.value)
    assert raised.value.file is None


def test_a_value_out_of_range_says_what_is_allowed():
    with pytest.raises(ScenarioError) as raised:
        Scenario.from_dict({"speed_kmh": -80})
    error = raised.value
    assert (error.key, error.value) == ("speed_kmh", -80.0)
    assert error.allowed == "finite and > 0 km/h"
    assert str(error) == "in <dict>: speed_kmh = -80 km/h: must be finite and > 0 km/h"


def test_a_wrong_kind_names_its_key_and_the_file(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('speed_kmh = 80\n[wheel]\nmodel = "lumped"\n')
    with pytest.raises(ScenarioError) as raised:
        Scenario.from_toml(path)
    assert raised.value.key == "model"
    assert raised.value.file == str(path)
    assert "unknown variant `lumped`" in str(raised.value)


def test_a_missing_file_is_a_scenario_error(tmp_path):
    with pytest.raises(ScenarioError) as raised:
        railnoise.run(tmp_path / "absent.toml")
    assert "cannot read the scenario" in str(raised.value)


@pytest.mark.parametrize(
    "call",
    [
        lambda: railnoise.run(speed_kmh=math.nan),
        lambda: railnoise.run(speed_kmh=-5),
        lambda: railnoise.run(history="some"),
        lambda: railnoise.sweep(None, [0.0, 80.0], progress=False),
        lambda: railnoise.sweep(None, [80.0], [-10.0], progress=False),
        lambda: railnoise.sweep(None, ["fast"], progress=False),
        lambda: railnoise.sweep(None, [math.inf], progress=False),
        lambda: railnoise.run({"speed_kmh": 80, "defect": [{"kind": "new-flat", "depth_mm": 2}]}),
        lambda: Scenario.from_dict([1, 2]),
        lambda: Scenario.from_dict({"speed_kmh": object()}),
        lambda: Scenario.from_text("speed_kmh = "),
    ],
)
def test_bad_input_raises_a_scenario_error(call):
    with pytest.raises(ScenarioError):
        call()


def test_a_user_can_catch_every_failure_as_one_of_two_classes():
    assert issubclass(ScenarioError, ValueError)
    assert issubclass(ComputationError, RuntimeError)
    assert not issubclass(ScenarioError, ComputationError)


def test_help_is_useful():
    for function in (railnoise.run, railnoise.sweep, railnoise.track, railnoise.wheel_modes,
                     railnoise.hybrid_check, railnoise.Scenario.from_dict):
        assert function.__doc__ and len(function.__doc__) > 60, function
    assert "speed_kmh" in railnoise.run.__doc__
