"""Type hints of the afcis package (see __init__.py and README "Python")."""
from __future__ import annotations

import os
from typing import Any, Mapping, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

# Stub-only aliases (not names of the module).
_OverrideValue = Union[bool, int, float, str, bytes, Sequence[Union[bool, int, float, str]]]
_Overrides = Union[Mapping[str, _OverrideValue], Sequence[Union[str, bytes]], None]

class StudyError(ValueError):
    """Bad input: the message `afcis` prints (after "afcis: error: ") before exit status 2."""

class Study:
    """A validated study. Read by the CLI's reader; see afcis.load_study."""
    @property
    def kind(self) -> str:
        """simulate, compare, tune, sweep, fit, frequency or pareto ([study] kind)."""
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def source(self) -> str:
        """The study file, or "<string>" for TOML text."""
    @property
    def overrides(self) -> list[str]:
        """The --set texts given so far ("controller.kp=25000")."""
    @property
    def derived(self) -> dict[str, str]:
        """Keys whose default follows from others, with how."""
    @property
    def notes(self) -> list[str]: ...
    def resolved(self) -> dict[str, Any]:
        """Every key of the resolved study, defaults included, as nested dicts (summary.json's "configuration")."""
    def resolved_toml(self) -> str:
        """The resolved study as `afcis validate` prints it (units and ranges in comments)."""
    def set(self, path: str, value: _OverrideValue) -> None:
        """Overrides one key as `--set path=value` does (the study is read again with
        every override so far); raises StudyError and leaves the study unchanged if bad."""
    def copy(self) -> Study: ...
    def __copy__(self) -> Study: ...

class Result:
    """One simulation (afcis.simulate)."""
    @property
    def trace(self) -> dict[str, npt.NDArray[np.float64]]:
        """Column name (time_s, road_m, body_disp_m, ..., tyre_defl_m, mass_estimate_kg)
        -> a read-only float64 view of the C++ trace (one row per control sample; no
        copy). mass_estimate_kg is M' at each sample: constant unless
        controller.mass_estimator is "rls" or "nn"."""
    @property
    def metrics(self) -> dict[str, float | None]:
        """The docs/model.md section-7 metrics (units: summary.json's metric_units),
        final_mass_estimate (kg, M' at the last sample) among them; settling_time is
        None on a sine or iso8608 road (defined on bump, step and csv roads only)."""
    @property
    def diverged(self) -> bool: ...
    @property
    def reason(self) -> str | None:
        """Why it stopped ("|pl| > 10 Ps", ...), None if it did not diverge."""
    @property
    def divergence_time(self) -> float | None:
        """s, None if it did not diverge."""
    @property
    def rows(self) -> int: ...
    @property
    def columns(self) -> list[str]: ...
    @property
    def wall_time_s(self) -> float: ...
    @property
    def study(self) -> str: ...
    def to_pandas(self) -> Any:
        """The trace as a pandas.DataFrame (a copy; needs pandas)."""
    def _trace_buffer(self) -> tuple[int, int, int]: ...

class Objective:
    """A tune study's composite objective over its variables (see afcis.objective)."""
    def __init__(self, study: Study, *, unit: bool = False) -> None: ...
    def __call__(self, x: npt.ArrayLike) -> float:
        """The objective J at x."""
    def constraints(self, x: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """The constraint values g at x (<= 0 feasible), in [[constraints]] order."""
    def merit(self, x: npt.ArrayLike) -> float:
        """J + penalty_weight * sum(max(0, g))."""
    def feasible(self, x: npt.ArrayLike) -> bool: ...
    def evaluate(self, x: npt.ArrayLike) -> dict[str, Any]:
        """x (study values), objective, constraints, merit, feasible, diverged, metrics (mean over scenarios; None where not reported, as settling_time on a sine or ISO road)."""
    def study_values(self, x: npt.ArrayLike) -> list[float]:
        """The study's values at x (in unit mode: u mapped and clamped)."""
    def start_points(self) -> list[list[float]]:
        """The CLI's starts: the initial values, then the seeded Latin hypercube."""
    @property
    def names(self) -> list[str]: ...
    @property
    def bounds(self) -> list[tuple[float, float]]: ...
    @property
    def x0(self) -> list[float]: ...
    @property
    def log_scale(self) -> list[bool]: ...
    @property
    def unit(self) -> bool: ...
    @property
    def constraint_names(self) -> list[str]: ...
    @property
    def penalty_weight(self) -> float: ...
    @property
    def algorithm(self) -> str: ...
    @property
    def evaluations(self) -> int: ...
    def scipy_constraints(self, bounds: bool = False) -> list[dict[str, Any]]: ...
    def nonlinear_constraint(self) -> Any: ...

def load_study(path_or_toml_text: Union[str, bytes, os.PathLike[str]], overrides: _Overrides = None) -> Study:
    """Reads a study file (a str without newline or '=', or a path) or TOML text,
    with overrides as `--set` ({"controller.kp": 25000} or ["controller.kp=25000"];
    a str value is the CLI's text). Raises StudyError."""

def simulate(study: Study, *, noise: float = 0.0, noise_seed: int = 1) -> Result:
    """One simulation, as `afcis simulate` (noise: Gaussian noise on the trace, a
    fraction of each column's RMS; the metrics stay those of the noise-free run)."""

def simulate_many(study: Study, points: Mapping[str, Sequence[Any] | npt.ArrayLike],
                  jobs: int | None = None) -> dict[str, npt.NDArray[Any]]:
    """Every metric, objective (if any), feasible, diverged per point, as the CLI sweep."""

def objective(study: Study, unit: bool = False) -> Objective: ...

def run(study: Study, out: str | os.PathLike[str] | None = None, jobs: int | None = None, *,
        results: str | os.PathLike[str] = "results", seed: int | None = None, resume: bool = False,
        quiet: bool = True) -> dict[str, Any]:
    """`afcis run`: any kind; returns summary.json's content."""
