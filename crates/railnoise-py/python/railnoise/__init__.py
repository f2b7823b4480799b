"""Impact forces and noise from railway wheel flats, after Wu & Thompson (2002).

The Python face of railnoise: the same scenarios (TOML files, or dictionaries with the same
keys), the same pipeline and the same numbers as the ``railnoise`` command line, with pandas
DataFrames where the command writes CSV files and dictionaries where it writes JSON. Every
computation runs in Rust without the interpreter lock; sweeps use every core.

>>> import railnoise
>>> result = railnoise.run(railnoise.Scenario.reference())
>>> result.summary["cases"][0]["peak_force_kn"]          # doctest: +SKIP
>>> table = railnoise.sweep("scenarios/flats-fig13.toml", range(10, 210, 10), [25, 50, 100])

Errors in a scenario or an argument raise :class:`ScenarioError` (a ``ValueError``) with the
command line's message and ``.key``, ``.value``, ``.allowed`` and ``.file`` where known; a
failure the user cannot fix raises :class:`ComputationError` (a ``RuntimeError``).

For studies larger than one machine, :mod:`railnoise.distributed` runs a sweep on a Dask
cluster.
"""

from __future__ import annotations

import io
import json
import os
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Optional, Union

import pandas as pd

from . import _railnoise as _native
from ._errors import ComputationError, ScenarioError

__all__ = [
    "Scenario",
    "ScenarioError",
    "ComputationError",
    "RunResult",
    "TrackResult",
    "WheelModesResult",
    "run",
    "sweep",
    "sweep_bands",
    "sweep_tables",
    "track",
    "wheel_modes",
    "hybrid_check",
    "NoiseResult",
    "NoiseSweepResult",
    "RadiationResult",
    "noise",
    "noise_sweep",
    "radiation",
    "cnossos_cases",
    "CnossosFlatResult",
    "wheel_receptance",
    "cnossos_flat",
]


class Scenario:
    """A railnoise scenario: the tables and keys of a scenario TOML file.

    Make one with :meth:`from_toml` (a file), :meth:`from_dict` (a dictionary with the keys of
    the TOML, units in the key names: ``speed_kmh``, ``depth_mm``), :meth:`from_text` or
    :meth:`reference`. It is parsed and every value checked against its range when made, so a
    bad key or value raises :class:`ScenarioError` at once. Files a scenario names (measured
    profiles, modal data) are read relative to its ``directory``.
    """

    def __init__(
        self,
        toml: str,
        source: str = "<string>",
        directory: Union[str, os.PathLike] = ".",
        from_file: bool = False,
    ):
        self._toml = toml
        self._source = source
        self._directory = str(directory)
        self._from_file = from_file
        for note in _native.check_scenario(self._arg()):
            warnings.warn(note, stacklevel=3)

    @classmethod
    def from_toml(cls, path: Union[str, os.PathLike]) -> "Scenario":
        """Reads a scenario file, as ``railnoise run PATH`` does."""
        text, source, directory = _native.read_scenario(os.fspath(path))
        return cls(text, source, directory, from_file=True)

    @classmethod
    def from_text(cls, toml: str, directory: Union[str, os.PathLike] = ".") -> "Scenario":
        """A scenario from its TOML text."""
        return cls(toml, "<string>", directory)

    @classmethod
    def from_dict(cls, data: dict, directory: Union[str, os.PathLike] = ".") -> "Scenario":
        """A scenario from a dictionary with the keys of the TOML (``None`` leaves a key out).

        ``Scenario.from_dict(s.to_dict())`` equals ``s``.
        """
        try:
            as_json = json.dumps(data, allow_nan=False)
        except (TypeError, ValueError) as error:
            raise ScenarioError(f"the scenario dictionary cannot be read: {error}") from None
        return cls(_native.scenario_toml(as_json), "<dict>", directory)

    @classmethod
    def reference(cls) -> "Scenario":
        """The built-in reference case (the paper's Fig. 10(b)), as ``railnoise run`` runs it."""
        return cls(_native.reference_toml(), "built-in reference scenario", ".")

    def to_dict(self) -> dict:
        """The scenario as a dictionary with the keys of the TOML (defaults left out)."""
        return json.loads(_native.scenario_json(self._toml))

    def to_toml(self) -> str:
        """The scenario's TOML text."""
        return self._toml

    @property
    def source(self) -> str:
        """Where the scenario came from: its path, ``<dict>`` or ``<string>``."""
        return self._source

    @property
    def directory(self) -> str:
        """Where the files the scenario names are read from."""
        return self._directory

    def replace(self, **keys: Any) -> "Scenario":
        """A copy with top-level keys or tables replaced (``speed_kmh=120``,
        ``defect=[...]``)."""
        data = self.to_dict()
        data.update(keys)
        return Scenario.from_dict(data, self._directory)

    def _arg(self) -> tuple:
        return (self._toml, self._source, self._directory, self._from_file)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Scenario):
            return NotImplemented
        return _native.scenarios_equal(self._toml, other._toml)

    def __repr__(self) -> str:
        return f"Scenario(source={self._source!r})"


ScenarioLike = Union[Scenario, str, os.PathLike, dict, None]


def _scenario(scenario: ScenarioLike) -> Optional[Scenario]:
    if scenario is None or isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, dict):
        return Scenario.from_dict(scenario)
    return Scenario.from_toml(scenario)


def _arg(scenario: ScenarioLike) -> Optional[tuple]:
    """A scenario, path or dictionary as the native functions take it (None: their default)."""
    chosen = _scenario(scenario)
    return None if chosen is None else chosen._arg()


# pandas before 3 parses floats exactly only when asked; from 3 it always does, and warns
# when asked.
_EXACT = {"float_precision": "round_trip"} if int(pd.__version__.split(".")[0]) < 3 else {}


def _frame(data: bytes) -> pd.DataFrame:
    """A CSV table of the command line as a DataFrame, every number exactly as written (the
    CSV holds each float's shortest exact decimal); only empty cells are missing values."""
    return pd.read_csv(
        io.BytesIO(data),
        keep_default_na=False,
        na_values=[""],
        dtype={"defect": str},
        **_EXACT,
    )


def _tables(files: list) -> dict:
    """The command's files by name: DataFrames for CSV, dictionaries for JSON."""
    out = {}
    for name, data in files:
        if name.endswith(".csv"):
            out[name] = _frame(data)
        else:
            out[name] = json.loads(data)
    return out


@dataclass
class RunResult:
    """What ``railnoise run`` writes, in memory."""

    #: ``summary.json``: per case, the peak and least forces, losses of contact, impacts.
    summary: dict
    #: ``time_history.csv``: one row per step (None with ``history="none"``).
    history: Optional[pd.DataFrame]
    #: ``force_spectrum.csv``: every harmonic and every one-third-octave band, dB re 1 N.
    force_spectrum: pd.DataFrame
    #: ``equivalent_roughness.csv``: per band, force, R_eq (dB re 1 µm, eq. 10) and x₀.
    equivalent_roughness: pd.DataFrame


def run(scenario: ScenarioLike = None, speed_kmh: Optional[float] = None, history: str = "full") -> RunResult:
    """Runs every case of a scenario at its speed (``railnoise run``).

    Args:
        scenario: a :class:`Scenario`, a path to a TOML file, a dictionary, or None for the
            built-in reference case.
        speed_kmh: the train speed [km/h], in place of the scenario's ``speed_kmh``.
        history: ``"full"`` (every step), ``"decimated"`` (at most 50 000 rows, as the command
            writes by default) or ``"none"``.

    Returns:
        A :class:`RunResult` with the summary, the time history and the spectra.
    """
    chosen = _scenario(scenario)
    if speed_kmh is not None:
        chosen = (chosen or Scenario.reference()).replace(speed_kmh=float(speed_kmh))
    tables = _tables(_native.run(_arg(chosen), history))
    return RunResult(
        summary=tables["summary.json"],
        history=tables.get("time_history.csv"),
        force_spectrum=tables["force_spectrum.csv"],
        equivalent_roughness=tables["equivalent_roughness.csv"],
    )


def _floats(values: Iterable[float], name: str) -> list:
    try:
        return [float(v) for v in values]
    except (TypeError, ValueError) as error:
        raise ScenarioError(f"{name}: a list of numbers is needed ({error})") from None


def sweep_tables(
    scenario: ScenarioLike,
    speeds_kmh: Iterable[float],
    loads_kn: Optional[Iterable[float]] = None,
    progress: bool = True,
) -> dict:
    """Both tables of ``railnoise sweep`` from one run: ``{"sweep.csv": ..., "sweep_bands.csv":
    ...}`` as DataFrames. See :func:`sweep`."""
    loads = None if loads_kn is None else _floats(loads_kn, "loads_kn")
    files = _native.sweep(_arg(scenario), _floats(speeds_kmh, "speeds_kmh"), loads, progress)
    return _tables(files)


def sweep(
    scenario: ScenarioLike,
    speeds_kmh: Iterable[float],
    loads_kn: Optional[Iterable[float]] = None,
    progress: bool = True,
) -> pd.DataFrame:
    """Every ``[[defect]]`` of a scenario at every speed [km/h] and load [kN], in parallel
    (``railnoise sweep``): one row per case × load × speed, the columns of ``sweep.csv``.

    ``loads_kn`` defaults to the scenario's load; ``progress`` shows a bar on standard error.
    For the band levels too, :func:`sweep_bands` or :func:`sweep_tables`.
    """
    return sweep_tables(scenario, speeds_kmh, loads_kn, progress)["sweep.csv"]


def sweep_bands(
    scenario: ScenarioLike,
    speeds_kmh: Iterable[float],
    loads_kn: Optional[Iterable[float]] = None,
    progress: bool = True,
) -> pd.DataFrame:
    """The one-third-octave levels of a sweep: one row per case, load, speed and band, the
    columns of ``sweep_bands.csv``. See :func:`sweep`."""
    return sweep_tables(scenario, speeds_kmh, loads_kn, progress)["sweep_bands.csv"]


@dataclass
class TrackResult:
    """What ``railnoise track`` writes, in memory."""

    #: ``track_receptance.csv``: the exact receptance, its rational fit and decay rates.
    receptance: pd.DataFrame
    #: ``track_fit.json``: the fit's coefficients, poles and errors.
    fit: dict


def track(scenario: ScenarioLike = None) -> TrackResult:
    """The track's receptance, its rational fit (eq. 7) and decay rates (``railnoise track``);
    the paper's Table 1 track for None."""
    tables = _tables(_native.track(_arg(scenario)))
    return TrackResult(receptance=tables["track_receptance.csv"], fit=tables["track_fit.json"])


@dataclass
class WheelModesResult:
    """What ``railnoise wheel-modes`` writes, in memory."""

    #: ``modes.csv``: one row per mode.
    modes: pd.DataFrame
    #: ``modes.json``: the modal wheel, as ``[modal_wheel] modes_file`` reads it back.
    modal_data: dict
    #: ``modal_wheel_receptance.csv``: its receptances beside the paper's wheels.
    receptance: pd.DataFrame


def wheel_modes(scenario: ScenarioLike = None) -> WheelModesResult:
    """The wheel's modes from its axisymmetric finite-element model (``railnoise
    wheel-modes``); the UIC 920 mm freight wheel preset for None."""
    tables = _tables(_native.wheel_modes(_arg(scenario)))
    return WheelModesResult(
        modes=tables["modes.csv"],
        modal_data=tables["modes.json"],
        receptance=tables["modal_wheel_receptance.csv"],
    )


def hybrid_check(scenario: ScenarioLike = None, grid: bool = False, progress: bool = True) -> pd.DataFrame:
    """The hybrid method against direct integration with the modal wheel (``railnoise
    hybrid-check``, section 5.3): the Fig. 16 case (or the scenario's cases), or with
    ``grid`` the Fig. 17 grid; the columns of ``hybrid.csv`` (``hybrid_grid.csv``)."""
    files = _native.hybrid_check(_arg(scenario), grid, progress)
    return next(iter(_tables(files).values()))


def _grid(values: Optional[Iterable[float]], name: str) -> Optional[str]:
    """Numbers as the command line's comma list; each float's repr reads back exactly."""
    if values is None:
        return None
    return ",".join(repr(v) for v in _floats(values, name))


@dataclass
class NoiseResult:
    """What ``railnoise noise`` writes, in memory."""

    #: ``noise.csv``: per source, speed and band, the sound power of wheel, rail, sleepers.
    levels: pd.DataFrame
    #: ``noise_components.csv``: the vertical and lateral parts of each.
    components: pd.DataFrame
    #: ``noise_sensitivity.csv``: how the levels move with the model's inputs.
    sensitivity: pd.DataFrame
    #: ``noise_summary.json``: A-weighted levels and the inputs the model used.
    summary: dict
    #: ``cnossos.csv`` when the scenario has a ``[cnossos]`` table, else None.
    cnossos: Optional[pd.DataFrame]


def noise(
    scenario: ScenarioLike = None,
    speeds_kmh: Optional[Iterable[float]] = None,
    input: Optional[str] = None,
    progress: bool = True,
) -> NoiseResult:
    """The sound power of one wheel and its track from each source of a scenario, its rolling
    roughness and its defects (``railnoise noise``, section 6.2).

    Args:
        scenario: a scenario, path or dictionary; None for the built-in Fig. 20 case (a new
            2 mm flat beside tread-braked roughness, 100 kN, 80 km/h).
        speeds_kmh: speeds [km/h]; the scenario's ``speed_kmh`` for None.
        input: what excites the model for a defect: ``"equivalent-roughness"`` (eq. 10, the
            paper's method) or ``"x0"``; the scenario's ``[noise] input`` for None.
        progress: a progress bar on standard error.
    """
    files = _native.noise(_arg(scenario), _grid(speeds_kmh, "speeds_kmh"), input, progress)
    tables = _tables(files)
    return NoiseResult(
        levels=tables["noise.csv"],
        components=tables["noise_components.csv"],
        sensitivity=tables["noise_sensitivity.csv"],
        summary=tables["noise_summary.json"],
        cnossos=tables.get("cnossos.csv"),
    )


@dataclass
class NoiseSweepResult:
    """What ``railnoise noise-sweep`` writes, in memory."""

    #: ``noise_sweep.csv``: A-weighted levels of every source, speed and load.
    levels: pd.DataFrame
    #: ``noise_slopes.csv``: their slopes against speed [dB per decade].
    slopes: pd.DataFrame


def noise_sweep(
    scenario: ScenarioLike = None,
    speeds_kmh: Optional[Iterable[float]] = None,
    loads_kn: Optional[Iterable[float]] = None,
    input: Optional[str] = None,
    progress: bool = True,
) -> NoiseSweepResult:
    """The A-weighted sound power of every source over speeds [km/h] × loads [kN], with its
    slopes against speed (``railnoise noise-sweep``, Figs. 21–23). None takes the scenario's
    ``[noise]`` grid (Fig. 21's 30–200 km/h without one) and load; None for the scenario is
    the built-in Fig. 21 sweep. ``input="x0"`` adds each flat's rows from its x₀ input."""
    files = _native.noise_sweep(
        _arg(scenario),
        _grid(speeds_kmh, "speeds_kmh"),
        _grid(loads_kn, "loads_kn"),
        input,
        progress,
    )
    tables = _tables(files)
    return NoiseSweepResult(levels=tables["noise_sweep.csv"], slopes=tables["noise_slopes.csv"])


@dataclass
class RadiationResult:
    """What ``railnoise radiation`` writes, in memory."""

    #: ``rail_radiation.csv``: the rail's radiation efficiencies per band.
    rail: pd.DataFrame
    #: ``sleeper_radiation.csv``: the sleeper's.
    sleeper: pd.DataFrame
    #: ``wheel_radiation.csv``: each wheel mode's per band (None with ``skip_wheel``).
    wheel: Optional[pd.DataFrame]
    #: ``radiation.json``: the wheel's table, as ``[radiation] radiation_file`` reads it back.
    wheel_table: Optional[dict]


def radiation(scenario: ScenarioLike = None, skip_wheel: bool = False) -> RadiationResult:
    """Radiation efficiencies of the rail, the sleeper and the wheel's modes per band
    (``railnoise radiation``); the default track and wheel for None. The wheel's, by
    boundary elements, take longest: ``skip_wheel`` leaves them out."""
    tables = _tables(_native.radiation(_arg(scenario), skip_wheel))
    return RadiationResult(
        rail=tables["rail_radiation.csv"],
        sleeper=tables["sleeper_radiation.csv"],
        wheel=tables.get("wheel_radiation.csv"),
        wheel_table=tables.get("radiation.json"),
    )


def cnossos_cases(cases: Union[pd.DataFrame, str, os.PathLike]) -> pd.DataFrame:
    """The CNOSSOS-EU railway emission of each case of a table in the format of the
    Commission's test workbook (``railnoise cnossos --cases``): its input columns as given,
    then the octave levels and the total [dB re 1 pW/m] to two decimals.

    ``cases`` is a DataFrame with the workbook's columns, or the path of its CSV file.
    """
    if isinstance(cases, pd.DataFrame):
        text, name = cases.to_csv(index=False), "<DataFrame>"
    else:
        text, name = _native.read_cases(os.fspath(cases))
    return _tables(_native.cnossos_cases(text, name))["cnossos_cases.csv"]


def wheel_receptance(scenario: ScenarioLike = None) -> pd.DataFrame:
    """The contact-point receptances of the wheel models, like Fig. 8 (``railnoise wheel``):
    the paper's two lumped wheels, the scenario's own chain if it has one, and its modal wheel
    (the UIC 920 mm preset for None); the columns of ``wheel_receptance.csv``."""
    return _tables(_native.wheel(_arg(scenario)))["wheel_receptance.csv"]


@dataclass
class CnossosFlatResult:
    """What ``railnoise cnossos-flat`` writes, in memory."""

    #: ``cnossos_flat_roughness.csv``: each flat's R_eq per CNOSSOS-EU wavelength band.
    roughness: pd.DataFrame
    #: ``cnossos_flat.csv``: the vehicle's CNOSSOS-EU levels without and with the flats.
    levels: pd.DataFrame


def cnossos_flat(
    scenario: ScenarioLike = None,
    speeds_kmh: Optional[Iterable[float]] = None,
    loads_kn: Optional[Iterable[float]] = None,
) -> CnossosFlatResult:
    """A flat's equivalent roughness (eq. 10) carried into the CNOSSOS-EU railway model as
    impact roughness (``railnoise cnossos-flat``): the vehicle's levels without and with the
    flats, at speeds [km/h] and loads [kN] (the scenario's for None); the built-in Fig. 20
    case for no scenario."""
    files = _native.cnossos_flat(
        _arg(scenario), _grid(speeds_kmh, "speeds_kmh"), _grid(loads_kn, "loads_kn")
    )
    tables = _tables(files)
    return CnossosFlatResult(roughness=tables["cnossos_flat_roughness.csv"], levels=tables["cnossos_flat.csv"])
