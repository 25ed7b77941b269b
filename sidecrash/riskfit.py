"""Injury risk versus side impact energy: the logit model of the paper's eq. 27, and Table 6.

Eq. 27 reads ``P = exp(a + b E) / (1 + exp(a + b E))`` with ``E = E_SI`` in kJ. The paper fitted
it in Statistica to the per-scenario risks of its model study over E_SI = 30-350 kJ and reports
no uncertainty. Here it is fitted, per body region and AIS level, as a fractional-response
binomial GLM (Papke-Wooldridge quasi-likelihood: family Binomial, logit link, the risks in
[0, 1] as the response) with heteroscedasticity-robust (sandwich, HC0 or HC1) standard errors (statsmodels' GLM
gives HC0 for every ``HCx``; HC1 adds the factor n / (n - 2) here);
see docs/model.md, section 7.

:func:`delta_v_table` repeats the paper's Table 6: for a struck car of mass ``m_B`` and a
change of speed ``dv``, ``E_KB* = 0.5 m_B dv^2``; ``W_DB`` follows from the study's relation
W_DB(E_KB*) at t_END, fitted here as a least-squares polynomial through the origin
(:func:`fit_wdb`; degree in the configuration, default 2: ``W_DB = c1 E + c2 E^2``); then
``E_SI = E_KB* + W_DB`` (eq. 2), the head and torso risks from the fitted eq.-27 curves and the
joint risk of eq. 28, ``1 - (1 - P_head)(1 - P_torso)`` (a fraction here, not a percentage).

:func:`fit_coefficients_experiments` fits the same curves to crash tests (the paper's dark marks
in Figs. 18-19) when at least a configured number of tests qualify, and records per curve why
not otherwise (``status``, ``reason``).

Configuration sections (same keys and defaults as the workflow schema):

``fit`` (:data:`DEFAULT_FIT`)
    ``E_SI_min_kJ``, ``E_SI_max_kJ`` (interval of E_SI [kJ] whose scenarios enter the fit),
    ``E_SI_data_min_kJ``, ``E_SI_data_max_kJ`` (the E_SI [kJ] those scenarios actually span),
    ``cov_type`` (``HC0`` or ``HC1``), ``confidence_level`` (of the coefficient intervals),
    ``head_ais_levels``, ``torso_ais_levels`` (AIS levels fitted per region).
``delta_v`` (:data:`DEFAULT_DELTA_V`)
    ``struck_mass_kg`` [kg], ``delta_v_kmh`` (list [km/h]), ``fit_degree`` (of W_DB(E_KB*)).
"""
from __future__ import annotations

import logging
import math
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from scipy.special import expit

from . import injury
from .columns import E_KB0_kJ, E_KB_END_kJ, E_SI_kJ, STATUS_COLUMN, STATUS_OK, W_DB_kJ
from .atomic import atomic_write_csv
from .errors import InputError
from .energy import translational_energy_kJ
from .schema import finite_number, require_keys

__all__ = [
    "DEFAULT_FIT",
    "DEFAULT_DELTA_V",
    "COEFFICIENT_COLUMNS",
    "REGIONS",
    "risk_column",
    "logit_risk",
    "LogitFit",
    "fit_logit",
    "fit_coefficients",
    "write_coefficients",
    "read_coefficients",
    "predict",
    "WdbFit",
    "fit_wdb",
    "delta_v_table",
    "write_delta_v_table",
    "write_fit",
    "check_config",
    "EXPERIMENT_FIT_COLUMNS",
    "fit_coefficients_experiments",
    "write_fit_experiments",
    "fitted_rows",
]

log = logging.getLogger(__name__)

#: Body regions with fitted risk curves, in table order.
REGIONS = ("head", "torso")

#: AIS levels that the per-scenario ES-2re risks provide, per region.
AVAILABLE_LEVELS: Mapping[str, tuple[int, ...]] = {"head": (2, 3, 4), "torso": (3, 4)}

#: Defaults of the ``fit`` configuration section (the same as the workflow schema's).
DEFAULT_FIT: dict[str, Any] = {
    "E_SI_min_kJ": 30.0,
    "E_SI_max_kJ": 350.0,
    "cov_type": "HC0",
    "confidence_level": 0.95,
    "head_ais_levels": [2, 3, 4],
    "torso_ais_levels": [3, 4],
}

#: Defaults of the ``delta_v`` configuration section (the paper's Table 6).
DEFAULT_DELTA_V: dict[str, Any] = {
    "struck_mass_kg": 1500.0,
    "delta_v_kmh": [32.0, 40.0],
    "fit_degree": 2,
}

#: Robust covariance types offered for the GLM.
COV_TYPES = ("HC0", "HC1")

#: Highest degree of the W_DB(E_KB*) polynomial.
MAX_FIT_DEGREE = 3

#: Fewest scenarios a logit fit accepts (two coefficients plus one degree of freedom).
MIN_FIT_POINTS = 3

#: IRLS settings of the GLM: iteration limit and convergence tolerance on the deviance.
GLM_MAX_ITER, GLM_TOL = 100, 1.0e-10

#: Names of the eq.-27 coefficients (intercept a [-], slope b [1/kJ]) and of the bounds of
#: their confidence intervals.
COEFFICIENTS, CI_COLUMNS = ("a", "b"), ("low", "high")

#: Columns of the coefficient table, in order.
COEFFICIENT_COLUMNS = (
    "region", "ais_level", "a", "b", "se_a", "se_b", "cov_ab", "a_ci_low", "a_ci_high", "b_ci_low",
    "b_ci_high", "n", "deviance", "E_SI_min_kJ", "E_SI_max_kJ", "E_SI_data_min_kJ", "E_SI_data_max_kJ",
)

#: Summary columns used: side impact energy and the struck car's kinetic energy at t = 0 and
#: t_END [kJ], its deformation work at t_END [kJ].
E_SI_COLUMN, E_KB0_COLUMN, E_KB_END_COLUMN, W_DB_COLUMN = E_SI_kJ, E_KB0_kJ, E_KB_END_kJ, W_DB_kJ



def risk_column(region: str, level: int) -> str:
    """Name of the per-scenario risk column (``P_head_AIS3``)."""
    return f"P_{region}_AIS{int(level)}"


def logit_risk(a: Any, b: Any, E_SI_kJ: Any) -> Any:
    """Eq. 27: ``exp(a + b E) / (1 + exp(a + b E))`` [-] for E_SI [kJ], a [-], b [1/kJ]."""
    return expit(np.asarray(a, dtype=float) + np.asarray(b, dtype=float) * np.asarray(E_SI_kJ, dtype=float))


# --------------------------------------------------------------------------------------------
# Configuration
# --------------------------------------------------------------------------------------------


def _finite(name: str, value: Any) -> float:
    return finite_number(name, value)


@dataclass(frozen=True)
class _FitConfig:
    e_min: float
    e_max: float
    cov_type: str
    confidence: float
    targets: tuple[tuple[str, int], ...]


def _fit_config(config: Mapping[str, Any]) -> _FitConfig:
    cfg = require_keys("fit", config, DEFAULT_FIT)
    e_min = _finite("fit.E_SI_min_kJ", cfg["E_SI_min_kJ"])
    e_max = _finite("fit.E_SI_max_kJ", cfg["E_SI_max_kJ"])
    if not e_max > e_min:
        raise InputError("fit.E_SI_max_kJ", cfg["E_SI_max_kJ"], f"a number > fit.E_SI_min_kJ = {e_min:g}")
    if cfg["cov_type"] not in COV_TYPES:
        raise InputError("fit.cov_type", cfg["cov_type"], "one of: " + ", ".join(COV_TYPES))
    confidence = _finite("fit.confidence_level", cfg["confidence_level"])
    if not 0.0 < confidence < 1.0:
        raise InputError("fit.confidence_level", confidence, "a number between 0 and 1 (exclusive)")
    targets = []
    for region in REGIONS:
        key = f"{region}_ais_levels"
        levels = cfg[key]
        allowed = AVAILABLE_LEVELS[region]
        if not isinstance(levels, (list, tuple)) or any(level not in allowed or isinstance(level, bool) for level in levels):
            raise InputError(f"fit.{key}", levels, "a list of AIS levels from: " + ", ".join(map(str, allowed)))
        targets += [(region, int(level)) for level in sorted(set(levels))]
    if not targets:
        raise InputError("fit", dict(cfg), "at least one AIS level in head_ais_levels or torso_ais_levels")
    return _FitConfig(e_min, e_max, cfg["cov_type"], confidence, tuple(targets))


def check_config(fit: Mapping[str, Any], delta_v: Mapping[str, Any]) -> None:
    """Validate the ``fit`` and ``delta_v`` sections (InputError naming the first bad key).

    Parameters
    ----------
    fit : Mapping
        All keys of :data:`DEFAULT_FIT`.
    delta_v : Mapping
        All keys of :data:`DEFAULT_DELTA_V`.
    """
    _fit_config(fit)
    _delta_v_config(delta_v)


# --------------------------------------------------------------------------------------------
# Logit fit (eq. 27)
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class LogitFit:
    """Result of :func:`fit_logit`.

    Attributes
    ----------
    result : statsmodels GLMResultsWrapper
        The statsmodels fit (robust HC0 covariance).
    cov_type : str
        ``HC0`` or ``HC1``.
    factor : float
        Factor on the HC0 covariance: 1 for HC0, n / (n - k) for HC1 [-].
    """

    result: Any
    cov_type: str
    factor: float

    @property
    def params(self) -> pd.Series:
        """Coefficients, index ``a`` [-] and ``b`` [1/kJ]."""
        return self.result.params

    @property
    def cov(self) -> pd.DataFrame:
        """Robust covariance of (a, b), indexed by name."""
        return self.factor * self.result.cov_params()

    @property
    def bse(self) -> pd.Series:
        """Robust standard errors, index ``a``, ``b``."""
        return math.sqrt(self.factor) * self.result.bse

    def conf_int(self, alpha: float = 0.05) -> pd.DataFrame:
        """Normal (Wald) confidence bounds: index ``a``, ``b``; columns ``low``, ``high``."""
        ci = self.result.conf_int(alpha=alpha).set_axis(list(CI_COLUMNS), axis=1)
        return ci.sub(self.params, axis=0).mul(math.sqrt(self.factor)).add(self.params, axis=0)

    @property
    def deviance(self) -> float:
        """Binomial (quasi-)deviance of the fit [-]."""
        return float(self.result.deviance)

    @property
    def nobs(self) -> int:
        """Number of scenarios fitted."""
        return int(self.result.nobs)


def fit_logit(E_SI_kJ: Any, risk: Any, cov_type: str = "HC0") -> LogitFit:
    """Fit eq. 27 to per-scenario risks as a fractional-response binomial GLM.

    Parameters
    ----------
    E_SI_kJ : array_like
        Side impact energies [kJ].
    risk : array_like
        Risks in [0, 1] [-], one per energy.
    cov_type : {"HC0", "HC1"}
        Robust (sandwich) covariance of the coefficients. statsmodels' GLM computes every
        ``HCx`` as HC0 (no small-sample factor), so HC1 is HC0 times n / (n - 2) here.

    Returns
    -------
    LogitFit
        ``params`` = (a [-], b [1/kJ]); ``bse``, ``conf_int()``, ``deviance``, ``nobs``; the
        statsmodels result in ``result``.

    Raises
    ------
    InputError
        Fewer than :data:`MIN_FIT_POINTS` points, risks outside [0, 1], non-finite values, a
        constant energy, or a fit that does not converge.

    Notes
    -----
    statsmodels warns of "perfect separation or prediction" whenever the fitted risks equal
    the data to 1e-8 absolute; for fractional responses that only means a close fit or very
    small risks (head AIS4+ at low energies), so the warning is ignored. Non-convergence is
    an error.
    """
    import statsmodels.api as sm
    from statsmodels.tools.sm_exceptions import ConvergenceWarning, PerfectSeparationWarning

    energy = np.asarray(E_SI_kJ, dtype=float)
    y = np.asarray(risk, dtype=float)
    if energy.shape != y.shape or energy.ndim != 1:
        raise InputError("risk", f"shape {y.shape}", f"a 1-d array of the shape of E_SI_kJ {energy.shape}")
    if energy.size < MIN_FIT_POINTS:
        raise InputError("E_SI_kJ", f"{energy.size} points", f"at least {MIN_FIT_POINTS} points in the fit interval")
    if not (np.all(np.isfinite(energy)) and np.all(np.isfinite(y))):
        raise InputError("risk", "non-finite values", "finite energies and risks")
    if np.any((y < 0) | (y > 1)):
        raise InputError("risk", f"range {y.min():g}..{y.max():g}", "risks in [0, 1]")
    if np.ptp(energy) == 0:
        raise InputError("E_SI_kJ", float(energy[0]), "at least two distinct energies")
    if cov_type not in COV_TYPES:
        raise InputError("cov_type", cov_type, "one of: " + ", ".join(COV_TYPES))
    design = pd.DataFrame({COEFFICIENTS[0]: np.ones_like(energy), COEFFICIENTS[1]: energy})
    model = sm.GLM(y, design, family=sm.families.Binomial())
    with warnings.catch_warnings():
        warnings.simplefilter("error", ConvergenceWarning)
        warnings.simplefilter("ignore", PerfectSeparationWarning)
        try:
            result = model.fit(cov_type="HC0", maxiter=GLM_MAX_ITER, tol=GLM_TOL)
        except ConvergenceWarning as exc:
            raise InputError("risk", f"{energy.size} points", f"data a logit curve can be fitted to ({exc})") from None
    if not np.all(np.isfinite(result.params)) or not np.all(np.isfinite(result.bse)):
        raise InputError("risk", f"{energy.size} points", "data with finite logit coefficients (no separation)")
    n, k = design.shape
    factor = 1.0 if cov_type == "HC0" else n / (n - k)
    return LogitFit(result, cov_type, factor)


def _study_rows(simulations: pd.DataFrame) -> pd.DataFrame:
    if STATUS_COLUMN not in simulations.columns:
        raise InputError("simulations", list(simulations.columns)[:8], f"a table with a {STATUS_COLUMN} column")
    return simulations.loc[simulations[STATUS_COLUMN] == STATUS_OK]


def fit_coefficients(simulations: pd.DataFrame, config: Mapping[str, Any]) -> pd.DataFrame:
    """Fit eq. 27 for every configured region and AIS level.

    Parameters
    ----------
    simulations : pandas.DataFrame
        The study table (``results/simulations.parquet``): ``status``, ``E_SI_kJ`` and the
        ``P_<region>_AIS<n>`` risk columns; only rows with ``status == "ok"`` and E_SI in the
        configured interval (inclusive) enter.
    config : Mapping
        The ``fit`` section (all keys of :data:`DEFAULT_FIT`).

    Returns
    -------
    pandas.DataFrame
        :data:`COEFFICIENT_COLUMNS`, one row per (region, level) in the order of
        :data:`REGIONS` and ascending level: a [-], b [1/kJ], their robust standard errors,
        their covariance cov_ab [1/kJ], the confidence bounds, the number of scenarios n, the
        (quasi-)deviance and the fit interval [kJ].
    """
    cfg = _fit_config(config)
    rows = _study_rows(simulations)
    energy = rows[E_SI_COLUMN].to_numpy(dtype=float)
    inside = (energy >= cfg.e_min) & (energy <= cfg.e_max)
    records = []
    for region, level in cfg.targets:
        column = risk_column(region, level)
        if column not in rows.columns:
            raise InputError("simulations", column, "a table with the risk column " + column)
        try:
            result = fit_logit(energy[inside], rows[column].to_numpy(dtype=float)[inside], cfg.cov_type)
        except InputError as exc:
            raise InputError(f"fit {column} over E_SI {cfg.e_min:g}-{cfg.e_max:g} kJ: {exc.field}", exc.value, exc.allowed) from None
        records.append(_coefficient_record(region, level, result, cfg))
    return _coefficient_frame(records)


def _coefficient_record(region: str, level: int, result: "LogitFit | None", cfg: _FitConfig, n: int = 0) -> dict[str, Any]:
    """One row of the coefficient table (NaN coefficients without a fit)."""
    record: dict[str, Any] = {"region": region, "ais_level": level}
    if result is None:
        record.update({name: math.nan for name in COEFFICIENT_COLUMNS[2:]})
        record.update({"n": n, "E_SI_min_kJ": cfg.e_min, "E_SI_max_kJ": cfg.e_max})
        return record
    alpha = 1.0 - cfg.confidence
    params, bse, ci = result.params, result.bse, result.conf_int(alpha=alpha)
    record.update({name: float(params[name]) for name in COEFFICIENTS})
    record.update({f"se_{name}": float(bse[name]) for name in COEFFICIENTS})
    record["cov_ab"] = float(result.cov.loc["a", "b"])  # robust covariance, for prediction bands
    record.update({f"{name}_ci_{side}": float(ci.loc[name, side]) for name in COEFFICIENTS for side in CI_COLUMNS})
    record.update({"n": result.nobs, "deviance": result.deviance, "E_SI_min_kJ": cfg.e_min, "E_SI_max_kJ": cfg.e_max})
    # Energies the fitted scenarios actually span (the curve beyond them is an extrapolation).
    energies = np.asarray(result.result.model.exog)[:, 1]
    record.update({"E_SI_data_min_kJ": float(energies.min()), "E_SI_data_max_kJ": float(energies.max())})
    log.info("%s: a = %.6g, b = %.6g 1/kJ (n = %d)", risk_column(region, level), params["a"], params["b"], result.nobs)
    return record


def _coefficient_frame(records: Sequence[Mapping[str, Any]], extra: Sequence[str] = ()) -> pd.DataFrame:
    frame = pd.DataFrame.from_records(list(records), columns=[*COEFFICIENT_COLUMNS, *extra])
    return frame.astype({"ais_level": "int64", "n": "int64"})


#: Extra columns of the experiments' coefficient table: the fit status and, if not fitted, why.
EXPERIMENT_FIT_COLUMNS = ("status", "reason")

#: Values of its ``status`` column.
FIT_FITTED, FIT_TOO_FEW, FIT_FAILED = "fitted", "too_few_tests", "failed"


def fit_coefficients_experiments(experiments: pd.DataFrame, config: Mapping[str, Any], min_tests: int) -> pd.DataFrame:
    """Fit eq. 27 to crash tests, per region and AIS level, where there are enough of them.

    The same fit as :func:`fit_coefficients` (fractional-response binomial GLM with robust
    errors, the ``fit`` section's E_SI interval, levels and covariance), over the successful
    tests with a finite E_SI inside the interval and a finite risk of the curve; a curve is
    fitted only when at least ``min_tests`` tests qualify.

    Parameters
    ----------
    experiments : pandas.DataFrame
        The experiments table (:func:`sidecrash.crashtest.experiments_table`): ``status``,
        ``E_SI_kJ`` and the ``P_<region>_AIS<n>`` columns (a missing column counts as no test).
    config : Mapping
        The ``fit`` section (all keys of :data:`DEFAULT_FIT`).
    min_tests : int
        Fewest qualifying tests for a fit (``experiments.min_tests_fit``, >= :data:`MIN_FIT_POINTS`).

    Returns
    -------
    pandas.DataFrame
        :data:`COEFFICIENT_COLUMNS` plus :data:`EXPERIMENT_FIT_COLUMNS`, one row per configured
        (region, level): ``status`` is ``fitted``, ``too_few_tests`` or ``failed`` (the data
        admit no logit fit, e.g. one energy only); ``reason`` says why not (empty when
        fitted); ``n`` is the number of qualifying tests; the coefficient columns are NaN when
        not fitted.
    """
    cfg = _fit_config(config)
    if isinstance(min_tests, bool) or not isinstance(min_tests, int) or min_tests < MIN_FIT_POINTS:
        raise InputError("experiments.min_tests_fit", min_tests, f"an integer >= {MIN_FIT_POINTS}")
    rows = _study_rows(experiments)
    energy = rows[E_SI_COLUMN].to_numpy(dtype=float) if E_SI_COLUMN in rows else np.full(len(rows), np.nan)
    with np.errstate(invalid="ignore"):
        inside = np.isfinite(energy) & (energy >= cfg.e_min) & (energy <= cfg.e_max)
    records = []
    for region, level in cfg.targets:
        column = risk_column(region, level)
        risk = rows[column].to_numpy(dtype=float) if column in rows else np.full(len(rows), np.nan)
        use = inside & np.isfinite(risk)
        n = int(use.sum())
        where = f"{n} successful test(s) with finite {E_SI_COLUMN} in {cfg.e_min:g}-{cfg.e_max:g} kJ and finite {column}"
        if n < min_tests:
            record = _coefficient_record(region, level, None, cfg, n)
            record.update(status=FIT_TOO_FEW, reason=f"{where}; experiments.min_tests_fit = {min_tests}")
            log.info("%s: not fitted (%s)", column, record["reason"])
        else:
            try:
                result = fit_logit(energy[use], risk[use], cfg.cov_type)
            except InputError as exc:
                record = _coefficient_record(region, level, None, cfg, n)
                record.update(status=FIT_FAILED, reason=f"{where}: {exc}")
                log.warning("%s: fit failed (%s)", column, record["reason"])
            else:
                record = _coefficient_record(region, level, result, cfg)
                record.update(status=FIT_FITTED, reason="")
        records.append(record)
    frame = _coefficient_frame(records, EXPERIMENT_FIT_COLUMNS)
    return frame.astype({"status": str, "reason": str})


def write_fit_experiments(experiments_path: str | Path, config: Mapping[str, Any], min_tests: int,
                          output: str | Path) -> pd.DataFrame:
    """Fit :func:`fit_coefficients_experiments` from ``experiments.parquet`` and write the CSV (atomic)."""
    frame = fit_coefficients_experiments(pd.read_parquet(experiments_path), config, min_tests)
    atomic_write_csv(output, frame[[*COEFFICIENT_COLUMNS, *EXPERIMENT_FIT_COLUMNS]])
    return frame


def fitted_rows(coefficients: pd.DataFrame) -> pd.DataFrame:
    """The rows of a coefficient table that hold a fit (all of a study table; ``fitted`` ones of
    an experiments table)."""
    if "status" in coefficients.columns:
        coefficients = coefficients.loc[coefficients["status"] == FIT_FITTED]
    return coefficients.loc[np.isfinite(coefficients["a"].to_numpy(dtype=float))
                            & np.isfinite(coefficients["b"].to_numpy(dtype=float))]


def write_coefficients(frame: pd.DataFrame, path: str | Path) -> Path:
    """Write the coefficient table as CSV (atomic; fixed float format, byte-stable)."""
    return atomic_write_csv(path, frame[list(COEFFICIENT_COLUMNS)])


def read_coefficients(path: str | Path) -> pd.DataFrame:
    """Read a coefficient table written by :func:`write_coefficients`."""
    try:
        frame = pd.read_csv(path)
    except (OSError, UnicodeDecodeError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise InputError(str(path), type(exc).__name__, "a readable coefficient table (CSV)") from None
    missing = [c for c in COEFFICIENT_COLUMNS if c not in frame.columns]
    if missing:
        raise InputError(str(path), missing, "a coefficient table with the columns " + ", ".join(COEFFICIENT_COLUMNS))
    if frame.empty:
        raise InputError(str(path), "no rows", "a coefficient table with at least one fitted curve")
    return frame


def predict(coefficients: pd.DataFrame, region: str, level: int, E_SI_kJ: Any) -> Any:
    """Risk of eq. 27 from a fitted coefficient table.

    Parameters
    ----------
    coefficients : pandas.DataFrame
        From :func:`fit_coefficients` or :func:`read_coefficients`.
    region : str
        ``head`` or ``torso``.
    level : int
        AIS level (the risk of AIS ``level``+).
    E_SI_kJ : float or array_like
        Side impact energy [kJ].

    Returns
    -------
    float or numpy.ndarray
        Risk [-] (a float for a scalar energy).

    Raises
    ------
    InputError
        No row for (region, level), or more than one.
    """
    match = coefficients.loc[(coefficients["region"] == region) & (coefficients["ais_level"] == int(level))]
    if len(match) != 1:
        available = ", ".join(f"{r} AIS{l}" for r, l in zip(coefficients["region"], coefficients["ais_level"]))
        raise InputError("region, level", (region, level), "a fitted pair: " + (available or "none"))
    row = match.iloc[0]
    value = logit_risk(row["a"], row["b"], E_SI_kJ)
    return float(value) if np.ndim(value) == 0 else value


# --------------------------------------------------------------------------------------------
# Table 6: risks for a change of speed Delta-V
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class WdbFit:
    """Least-squares polynomial through the origin, ``W_DB = sum_k c_k E^k`` (k = 1..degree).

    Attributes
    ----------
    coefficients : tuple of float
        c_1 [-], c_2 [1/kJ], ... (E and W_DB in kJ).
    struck_mass_kg : float
        Struck-car mass of the scenarios fitted [kg].
    E_KB_min_kJ, E_KB_max_kJ : float
        Range of E_KB* covered by the fitted scenarios [kJ].
    n : int
        Number of scenarios fitted.
    """

    coefficients: tuple[float, ...]
    struck_mass_kg: float
    E_KB_min_kJ: float
    E_KB_max_kJ: float
    n: int

    def __call__(self, E_KB_star_kJ: Any) -> Any:
        """W_DB [kJ] at E_KB* [kJ]."""
        energy = np.asarray(E_KB_star_kJ, dtype=float)
        return sum(c * energy ** (k + 1) for k, c in enumerate(self.coefficients))


def _delta_v_config(config: Mapping[str, Any]) -> dict[str, Any]:
    cfg = require_keys("delta_v", config, DEFAULT_DELTA_V)
    mass = _finite("delta_v.struck_mass_kg", cfg["struck_mass_kg"])
    if not mass > 0:
        raise InputError("delta_v.struck_mass_kg", mass, "a number > 0")
    speeds = cfg["delta_v_kmh"]
    if not isinstance(speeds, (list, tuple)) or not speeds:
        raise InputError("delta_v.delta_v_kmh", speeds, "a non-empty list of numbers > 0")
    for k, dv in enumerate(speeds):
        if not _finite(f"delta_v.delta_v_kmh[{k}]", dv) > 0:
            raise InputError(f"delta_v.delta_v_kmh[{k}]", dv, "a number > 0")
    degree = cfg["fit_degree"]
    if isinstance(degree, bool) or not isinstance(degree, int) or not 1 <= degree <= MAX_FIT_DEGREE:
        raise InputError("delta_v.fit_degree", degree, f"an integer 1..{MAX_FIT_DEGREE}")
    return {"struck_mass_kg": mass, "delta_v_kmh": [float(v) for v in speeds], "fit_degree": degree}


def fit_wdb(simulations: pd.DataFrame, struck_mass_kg: float, degree: int = DEFAULT_DELTA_V["fit_degree"]) -> WdbFit:
    """Fit W_DB(t_END) against E_KB*(t_END) = E_KB(t_END) - E_KB(0) over the study.

    The scenarios used are the successful ones whose struck-car mass is the one of the study
    closest to ``struck_mass_kg`` (all of them when the study has a single struck mass).

    Parameters
    ----------
    simulations : pandas.DataFrame
        The study table (``struck_mass_kg``, ``E_KB_END_kJ``, ``E_KB0_kJ``, ``W_DB_kJ``).
    struck_mass_kg : float
        Struck-car mass wanted [kg].
    degree : int
        Degree of the polynomial through the origin (1..:data:`MAX_FIT_DEGREE`).

    Returns
    -------
    WdbFit
    """
    rows = _study_rows(simulations)
    if len(rows) < degree + 1:
        raise InputError("simulations", f"{len(rows)} successful scenarios", f"at least {degree + 1} for a degree-{degree} fit")
    masses = np.unique(rows["struck_mass_kg"].to_numpy(dtype=float))
    chosen = float(masses[np.argmin(np.abs(masses - struck_mass_kg))])
    rows = rows.loc[rows["struck_mass_kg"] == chosen]
    e_kb = (rows[E_KB_END_COLUMN] - rows[E_KB0_COLUMN]).to_numpy(dtype=float)
    w_db = rows[W_DB_COLUMN].to_numpy(dtype=float)
    design = np.column_stack([e_kb ** (k + 1) for k in range(degree)])
    coefficients, *_ = np.linalg.lstsq(design, w_db, rcond=None)
    return WdbFit(tuple(float(c) for c in coefficients), chosen, float(e_kb.min()), float(e_kb.max()), int(len(rows)))


def delta_v_table(simulations: pd.DataFrame, coefficients: pd.DataFrame, config: Mapping[str, Any],
                  extrapolate: bool = False) -> pd.DataFrame:
    """The paper's Table 6: injury risks for a struck car's change of speed Delta-V.

    Parameters
    ----------
    simulations : pandas.DataFrame
        The study table (for W_DB(E_KB*), see :func:`fit_wdb`).
    coefficients : pandas.DataFrame
        The fitted eq.-27 coefficients (:func:`fit_coefficients`).
    config : Mapping
        The ``delta_v`` section (all keys of :data:`DEFAULT_DELTA_V`).
    extrapolate : bool
        Also give numbers beyond the model data (default False: see Notes).

    Returns
    -------
    pandas.DataFrame
        One row per Delta-V: ``delta_v_kmh`` [km/h], ``struck_mass_kg`` [kg], ``E_KB_star_kJ``
        = 0.5 m dv^2 [kJ], ``W_DB_kJ`` (fitted) [kJ], ``E_SI_kJ`` = E_KB* + W_DB [kJ], one
        ``P_<region>_AIS<n>`` per fitted curve and ``P_joint_AIS<n>`` (eq. 28) per level fitted
        for both regions [-]; then the fit used: ``W_DB_fit_struck_mass_kg`` [kg],
        ``W_DB_fit_c1``.. (c_k in kJ^(1-k)), ``W_DB_fit_n``, ``extrapolated`` (E_KB* outside
        the fitted scenarios' range or E_SI outside the E_SI the fitted scenarios span) and
        ``note`` (why a row has no value; empty otherwise).

    Notes
    -----
    The same policy as the figures and ``sidecrash risk``: no number beyond the model data.
    Without ``extrapolate``, a row whose E_KB* lies outside the scenarios of the W_DB(E_KB*)
    fit has no W_DB, E_SI or risks (NaN), and a row whose E_SI lies outside the E_SI of the
    scenarios the logit curves were fitted to has no risks; ``note`` says which and why.
    """
    cfg = _delta_v_config(config)
    wdb = fit_wdb(simulations, cfg["struck_mass_kg"], cfg["fit_degree"])
    e_kb = translational_energy_kJ(cfg["struck_mass_kg"], np.asarray(cfg["delta_v_kmh"], dtype=float))
    w_db = np.asarray(wdb(e_kb), dtype=float)
    e_si = e_kb + w_db
    table = pd.DataFrame({
        "delta_v_kmh": cfg["delta_v_kmh"],
        "struck_mass_kg": cfg["struck_mass_kg"],
        "E_KB_star_kJ": e_kb,
        "W_DB_kJ": w_db,
        "E_SI_kJ": e_si,
    })
    pairs = list(zip(coefficients["region"], coefficients["ais_level"].astype(int)))
    for region, level in pairs:
        table[risk_column(region, level)] = np.asarray(predict(coefficients, region, level, e_si), dtype=float)
    levels = sorted({lv for r, lv in pairs if r == "head"} & {lv for r, lv in pairs if r == "torso"})
    for level in levels:
        table[f"P_joint_AIS{level}"] = injury.joint_risk(table[risk_column("head", level)].to_numpy(),
                                                         table[risk_column("torso", level)].to_numpy())
    table["W_DB_fit_struck_mass_kg"] = wdb.struck_mass_kg
    for k, c in enumerate(wdb.coefficients):
        table[f"W_DB_fit_c{k + 1}"] = c
    table["W_DB_fit_n"] = wdb.n
    e_lo, e_hi = _fitted_energy_range(simulations, coefficients)
    beyond_wdb = (e_kb < wdb.E_KB_min_kJ) | (e_kb > wdb.E_KB_max_kJ)
    beyond_fit = (e_si < e_lo) | (e_si > e_hi)
    table["extrapolated"] = beyond_wdb | beyond_fit
    notes = []
    for k in range(len(table)):
        if beyond_wdb[k]:
            notes.append(f"beyond the model data: E_KB* = {e_kb[k]:.4g} kJ outside the {wdb.E_KB_min_kJ:.4g}-"
                         f"{wdb.E_KB_max_kJ:.4g} kJ of the W_DB(E_KB*) fit")
        elif beyond_fit[k]:
            notes.append(f"beyond the model data: E_SI = {e_si[k]:.4g} kJ outside the {e_lo:.4g}-{e_hi:.4g} kJ "
                         "the fitted scenarios span")
        else:
            notes.append("")
    if extrapolate:
        notes = [f"{n} (extrapolated on request)" if n else n for n in notes]
    else:
        risks = [c for c in table.columns if c.startswith("P_")]
        table.loc[beyond_wdb | beyond_fit, risks] = np.nan
        table.loc[beyond_wdb, ["W_DB_kJ", "E_SI_kJ"]] = np.nan
        notes = [f"{n}; no value (extrapolate to compute)" if n else n for n in notes]
    table["note"] = notes
    return table


def _fitted_energy_range(simulations: pd.DataFrame, coefficients: pd.DataFrame) -> tuple[float, float]:
    """Smallest and largest E_SI [kJ] of the scenarios inside the logit fit interval."""
    energy = _study_rows(simulations)[E_SI_COLUMN].to_numpy(dtype=float)
    lo, hi = float(coefficients["E_SI_min_kJ"].max()), float(coefficients["E_SI_max_kJ"].min())
    inside = energy[(energy >= lo) & (energy <= hi)]
    if inside.size == 0:
        raise InputError("simulations", "no scenario", f"scenarios with E_SI in the fit interval {lo:g}-{hi:g} kJ")
    return float(inside.min()), float(inside.max())


def write_delta_v_table(simulations_path: str | Path, coefficients_path: str | Path, config: Mapping[str, Any],
                        output: str | Path, extrapolate: bool = False) -> pd.DataFrame:
    """Compute :func:`delta_v_table` from the study files and write it as CSV (atomic)."""
    table = delta_v_table(pd.read_parquet(simulations_path), read_coefficients(coefficients_path), config, extrapolate)
    atomic_write_csv(output, table)
    return table


def write_fit(simulations_path: str | Path, config: Mapping[str, Any], output: str | Path) -> pd.DataFrame:
    """Fit the coefficients from ``simulations.parquet`` and write the CSV table (atomic)."""
    frame = fit_coefficients(pd.read_parquet(simulations_path), config)
    write_coefficients(frame, output)
    return frame
