"""The Dask sweep equals the local sweep exactly, and a failure is an error, never a short
DataFrame."""

import threading
import time

import pandas as pd
import pytest

distributed = pytest.importorskip("distributed")

import railnoise  # noqa: E402
import railnoise.distributed  # noqa: E402

from conftest import REPO  # noqa: E402

FIG13 = str(REPO / "scenarios" / "flats-fig13.toml")
SPEEDS = list(range(10, 210, 10))
LOADS = [25.0, 50.0, 100.0]


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    with distributed.Client(cluster) as client:
        yield client
    cluster.close()


def test_240_cases_on_two_workers_equal_the_local_sweep(client):
    local = railnoise.sweep(FIG13, SPEEDS, LOADS, progress=False)
    assert len(local) == 240
    for chunk_size in (None, 1, 3):
        remote = railnoise.distributed.sweep(client, FIG13, SPEEDS, LOADS, chunk_size=chunk_size)
        pd.testing.assert_frame_equal(remote, local, check_exact=True)


def test_a_fleet_given_as_defects_equals_its_local_sweep(client):
    fleet = [
        {"kind": "rounded-flat", "depth_mm": 0.2 + 0.3 * i, "length_mm": 60.0 + 10 * i, "name": f"wheel {i}"}
        for i in range(5)
    ]
    scenario = railnoise.Scenario.from_toml(FIG13)
    local = railnoise.sweep_tables(scenario.replace(defect=fleet), [40, 120], progress=False)
    remote = railnoise.distributed.sweep_tables_on(client, scenario, [40, 120], defects=fleet, chunk_size=2)
    for name in ("sweep.csv", "sweep_bands.csv"):
        pd.testing.assert_frame_equal(remote[name], local[name], check_exact=True)
    assert list(remote["sweep.csv"]["defect"].unique()) == [f"wheel {i}" for i in range(5)]


def test_a_chunk_that_raises_is_an_error_with_its_key(client):
    fleet = [
        {"kind": "rounded-flat", "depth_mm": 1.0, "length_mm": 90.0},
        {"kind": "rounded-flat", "depth_mm": 1.0},
    ]
    with pytest.raises(railnoise.ScenarioError) as raised:
        railnoise.distributed.sweep(client, FIG13, [80], defects=fleet, chunk_size=1, retries=0)
    assert raised.value.key == "length_mm"


def test_a_bad_argument_is_refused_before_anything_is_sent(client):
    with pytest.raises(railnoise.ScenarioError):
        railnoise.distributed.sweep(client, FIG13, [80], defects=[{"kind": "square-flat"}])
    with pytest.raises(railnoise.ScenarioError):
        railnoise.distributed.sweep(client, FIG13, [80], chunk_size=-1)


class ShortClient:
    """A client whose cluster loses the last row of every chunk's tables."""

    def nthreads(self):
        return {"worker": 1}

    def submit(self, function, *args, **_):
        return function(*args)

    def gather(self, tables):
        return [{name: table.iloc[:-1] for name, table in chunk.items()} for chunk in tables]


def test_a_short_result_is_an_error():
    with pytest.raises(RuntimeError, match="rows where 8 were due"):
        railnoise.distributed.sweep(ShortClient(), FIG13, [60, 120], chunk_size=2)


def test_a_restart_mid_run_is_an_error_or_the_whole_result(client):
    # Twice the work of the other tests, so that the restart usually lands mid-run; either
    # outcome is right, a short table never is.
    speeds = list(range(5, 205, 5))
    local = railnoise.sweep(FIG13, speeds, LOADS, progress=False)
    outcome = {}

    def run():
        try:
            outcome["table"] = railnoise.distributed.sweep(
                client, FIG13, speeds, LOADS, chunk_size=1, retries=0
            )
        except BaseException as error:  # noqa: BLE001: whatever the cluster raises
            outcome["error"] = error

    worker = threading.Thread(target=run)
    worker.start()
    time.sleep(0.2)
    client.restart()
    worker.join(timeout=120)
    assert not worker.is_alive()
    if "table" in outcome:
        pd.testing.assert_frame_equal(outcome["table"], local, check_exact=True)
    else:
        assert isinstance(outcome["error"], BaseException)
        assert "table" not in outcome
