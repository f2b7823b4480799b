"""Sweeps larger than one machine, on a Dask cluster (``dask.distributed``).

A fleet study (every flat the wheel-impact detectors reported × speeds × loads) is cut into
chunks of consecutive defects; each chunk is one task, which a worker runs with
:func:`railnoise.sweep_tables` on all of its cores. The chunks' tables are joined in order:
the result is the local sweep's, row for row and number for number.

>>> from dask.distributed import Client, LocalCluster
>>> client = Client(LocalCluster(n_workers=2))              # or Client("tcp://scheduler:8786")
>>> table = railnoise.distributed.sweep(client, "fleet.toml", range(10, 210, 10), [25, 50, 100])

A failed task (a worker lost, a chunk that raised) is retried ``retries`` times; after that
the error is raised here. A result is never returned short: its rows are counted.

Every worker needs railnoise installed (the same version as the client), and the files a
scenario names (measured profiles) at the same path.
"""

from __future__ import annotations

import os
from typing import Iterable, List, Optional, Sequence, Tuple

import pandas as pd

from . import Scenario, ScenarioError, ScenarioLike, _floats, _scenario, sweep_tables

__all__ = ["sweep", "sweep_tables_on"]


def _chunk(scenario: dict, directory: str, speeds: List[float], loads: Optional[List[float]]) -> dict:
    """One task: the sweep of some defects at some loads, on a worker."""
    part = Scenario.from_dict(scenario, directory)
    return sweep_tables(part, speeds, loads, progress=False)


def _plan(defects: Sequence[dict], loads: Optional[List[float]], chunk_size: int) -> List[Tuple[slice, Optional[List[float]]]]:
    """Chunks in the order of the local sweep (defect × load × speed): consecutive defects
    with every load, or, one defect a chunk, each load on its own."""
    chunks = []
    for start in range(0, len(defects), chunk_size):
        part = slice(start, start + chunk_size)
        if chunk_size == 1 and loads is not None and len(loads) > 1:
            chunks.extend((part, [load]) for load in loads)
        else:
            chunks.append((part, loads))
    return chunks


def _default_chunk_size(client, defects: int) -> int:
    """About four chunks per worker thread, so that a slow chunk does not hold up the end."""
    try:
        threads = sum(client.nthreads().values())
    except Exception:  # a client without workers yet
        threads = 1
    return max(1, -(-defects // (4 * max(threads, 1))))


def sweep_tables_on(
    client,
    scenario: ScenarioLike,
    speeds_kmh: Iterable[float],
    loads_kn: Optional[Iterable[float]] = None,
    defects: Optional[Sequence[dict]] = None,
    chunk_size: Optional[int] = None,
    retries: int = 2,
) -> dict:
    """Both tables of the sweep (``sweep.csv`` and ``sweep_bands.csv``) computed on the
    cluster of ``client``; see :func:`sweep`."""
    base = _scenario(scenario) or Scenario.reference()
    data = base.to_dict()
    if defects is not None:
        data["defect"] = list(defects)
    # Parsed and checked here, whole, before anything is sent.
    whole = Scenario.from_dict(data, base.directory)
    fleet = whole.to_dict().get("defect", [])
    if not fleet:
        raise ScenarioError("the scenario has no [[defect]] to sweep", key="defect")
    speeds = _floats(speeds_kmh, "speeds_kmh")
    loads = None if loads_kn is None else _floats(loads_kn, "loads_kn")
    size = chunk_size or _default_chunk_size(client, len(fleet))
    if size < 1:
        raise ScenarioError(f"chunk_size = {size}: must be at least 1", key="chunk_size", value=size)
    futures = []
    for part, chunk_loads in _plan(fleet, loads, size):
        chunk = dict(data, defect=fleet[part])
        futures.append(
            client.submit(_chunk, chunk, whole.directory, speeds, chunk_loads, retries=retries, pure=False)
        )
    tables = client.gather(futures)
    joined = {
        name: pd.concat([t[name] for t in tables], ignore_index=True)
        for name in ("sweep.csv", "sweep_bands.csv")
    }
    expected = len(fleet) * (1 if loads is None else len(loads)) * len(speeds)
    got = len(joined["sweep.csv"])
    if got != expected:
        raise RuntimeError(f"the distributed sweep returned {got} rows where {expected} were due")
    points = joined["sweep.csv"][["defect", "load_kn", "speed_kmh"]]
    if points.duplicated().any():
        repeated = points[points.duplicated()]["defect"].iloc[0]
        raise ScenarioError(f"defect label {repeated!r} is given to more than one [[defect]]", key="name")
    return joined


def sweep(
    client,
    scenario: ScenarioLike,
    speeds_kmh: Iterable[float],
    loads_kn: Optional[Iterable[float]] = None,
    defects: Optional[Sequence[dict]] = None,
    chunk_size: Optional[int] = None,
    retries: int = 2,
) -> pd.DataFrame:
    """:func:`railnoise.sweep` on a Dask cluster: the same DataFrame (the columns of
    ``sweep.csv``, rows in the order defect × load × speed), computed by the workers.

    Args:
        client: a ``dask.distributed.Client``.
        scenario: the wheel, track and settings (a :class:`~railnoise.Scenario`, a path or a
            dictionary); its ``[[defect]]`` tables are the fleet unless ``defects`` is given.
        speeds_kmh: train speeds [km/h].
        loads_kn: static wheel loads [kN]; the scenario's for None.
        defects: the fleet, as ``[[defect]]`` dictionaries (``{"kind": "rounded-flat",
            "depth_mm": 1.2, "length_mm": 95.0, "name": "wheel 4711"}``).
        chunk_size: defects per task; by default about four tasks per worker thread.
        retries: how many times a failed task is run again before the error is raised.

    Raises:
        ScenarioError: a bad scenario, defect or argument (checked before anything is sent,
            or raised by the task that met it).
        Exception: whatever the cluster raised once a task's retries ran out (a lost worker:
            ``KilledWorker``; a restart: ``CancelledError``).
    """
    tables = sweep_tables_on(client, scenario, speeds_kmh, loads_kn, defects, chunk_size, retries)
    return tables["sweep.csv"]
