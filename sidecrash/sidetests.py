"""Standard side-impact test configurations beside published test and field figures.

Two configurations are bundled as scenarios (``config/scenarios/``): the US NCAP / FMVSS 214
moving deformable barrier (1368 kg at 62 km/h, wheels crabbed 27 degrees) and the original IIHS
side test (1500 kg at 50 km/h), both into the standing struck car of sedan-2001. The NCAP
barrier has its published honeycomb face (``fmvss214-mdb``, :mod:`sidecrash.barrier`); the
IIHS barrier's face is a labelled stand-in (``iihs-side-mdb`` says why). :func:`side_test_comparison`
runs every test with the face half and twice as stiff (a honeycomb's strengths, a stand-in's
zone coefficients) and flags each quantity of a stand-in face that moves by more than
:data:`FACE_SENSITIVE_PCT`: those depend on the stand-in and say little about the model.

The published figures, with their sources, are data (``sidecrash/data/sidetests/published.yaml``;
sources by key in ``docs/references.md``: FMVSS214, crashvlm, IIHS-SMASH, IIHS-tables, NASS-side,
Chudnovsky2016). Field injury risks are drawn
beside the model's joint risk versus Delta-V by :func:`sidecrash.plotting.sidetests.plot_field_risk`, labelled as field
data, never used as calibration targets.
"""
from __future__ import annotations

import copy
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .columns import E_SI_kJ
from .units import G_ACCEL_m_s2, KMH_TO_M_S
from .atomic import atomic_write_csv
from .errors import InputError
from .params import load_parameter_set
from .scenario import Scenario
from .simulation import simulate
from . import schema
from .yamlio import read_yaml_file

__all__ = ["COMPARISON_COLUMNS", "FACE_SENSITIVE_PCT", "accelerometer_crush", "accelerometer_crush_of", "barrier_and_yaw_kinematics",
           "filtered_as_recorded", "load_published", "model_quantities", "side_test_comparison", "write_side_test_comparison"]

#: The bundled published figures.
PUBLISHED_FILE = Path(__file__).resolve().parent / "data" / "sidetests" / "published.yaml"
#: A quantity that moves by more than this when the stand-in face is halved or doubled in
#: stiffness is flagged as depending on the stand-in [%].
FACE_SENSITIVE_PCT = 10.0
#: Columns of the comparison table.
COMPARISON_COLUMNS = ("test", "quantity", "unit", "model", "model_face_half", "model_face_double",
                      "face_sensitivity_pct", "stand_in_sensitive", "published_low", "published_high",
                      "published_mean", "within_range", "source", "note")

#: Model quantities compared: name -> (unit, description of the model's definition).
QUANTITIES = {
    "delta_v_B_kmh": ("km/h", "struck car's Delta-V at separation"),
    "t_max_crush_ms": ("ms", "time of the largest mutual crush (approach of the two CGs across the struck side; t_END is its first stationary point)"),
    "dynamic_crush_mm": ("mm", "largest approach of the two CGs across the struck side"),
    "t_max_crush_accel_ms": ("ms", "time of maximum crush as the tests' figure was derived: the barrier's and the struck car's CG accelerations integrated from the barrier's travel speed (accelerometer_crush)"),
    "dynamic_crush_accel_mm": ("mm", "dynamic crush as the tests' figure was derived (accelerometer_crush)"),
    "static_crush_mm": ("mm", "residual crush (dynamic less elastic recovery) of the compartment zones (B3-B5), largest"),
    "max_crush_cm": ("cm", "residual crush of the compartment zones (B3-B5), largest"),
    "b_pillar_to_seat_centreline_cm": ("cm", "residual B-pillar crush less the side-to-seat-centreline distance"),
    "residual_crush_B4_mm": ("mm", "residual crush of the B-pillar zone B4"),
    "face_crush_mm": ("mm", "largest crush of the striking body's zones (a barrier's face)"),
    "restitution": ("-", "restitution along the contact normal (NaN: no separation)"),
    "first_peak_g": ("g", "first peak of the struck car's lateral CG acceleration, before 10 ms"),
    "t_first_peak_ms": ("ms", "time of that first peak"),
    "first_peak_cfc60_g": ("g", "first peak of the struck car's lateral CG acceleration before 10 ms, filtered CFC 60 as the tests' figure was"),
    "t_first_peak_cfc60_ms": ("ms", "time of that filtered first peak"),
    "t_half_delta_v_ms": ("ms", "time at which the struck car's lateral CG velocity reaches half its peak"),
    "v50_over_peak": ("-", "struck car's lateral CG velocity at 50 ms over its peak"),
    "peak_delta_v_m_s": ("m/s", "peak lateral Delta-V of the struck car's CG"),
    "t_separation_ms": ("ms", "separation (end of the run when the cars still touch)"),
    "v50_m_s": ("m/s", "struck car's lateral CG velocity at 50 ms"),
    "barrier_delta_v_150ms_m_s": ("m/s", "striking body's longitudinal CG acceleration integrated from contact to 150 ms (a barrier's axis Delta-V, as its accelerometer gives it)"),
    "barrier_peak_decel_cfc60_g": ("g", "striking body's largest longitudinal CG deceleration, filtered CFC 60"),
    "t_barrier_peak_decel_cfc60_ms": ("ms", "time of that largest deceleration"),
    "yaw_100ms_deg": ("deg", "struck car's yaw at 100 ms, positive with the nose turning toward the striking body"),
    "yaw_150ms_deg": ("deg", "struck car's yaw at 150 ms, positive with the nose turning toward the striking body"),
    E_SI_kJ: ("kJ", "side impact energy (eq. 2)"),
    "HIC36": ("-", "head injury criterion"),
    "rib_deflection_mm": ("mm", "largest rib deflection"),
    "P_head_AIS3": ("-", "head AIS3+ risk"),
    "P_torso_AIS3": ("-", "torso AIS3+ risk"),
    "P_joint_AIS4": ("-", "joint AIS4+ risk (eq. 28)"),
}


def load_published(path: str | Path | None = None) -> dict[str, Any]:
    """The published side-test and field figures (a YAML data file of the schema
    ``sidecrash/data/schemas/sidetests.schema.yaml``; default: the bundled one)."""
    data = read_yaml_file(Path(path) if path is not None else PUBLISHED_FILE, "side_tests.published")
    schema.validate(data, "sidetests", "side_tests.published")
    return dict(data)


def model_quantities(result, params: Mapping[str, Any] | None = None) -> dict[str, float]:
    """The compared quantities (:data:`QUANTITIES`) of one simulation result.

    Parameters
    ----------
    result : SimulationResult
    params : mapping, optional
        The run's parameter set (default: loaded from the result's scenario).
    """
    s, ts = result.summary, result.timeseries
    side = _struck_side_sign(result)
    psi = ts["psi_B_rad"].to_numpy()
    lateral = side * (-(ts["x_A_m"] - ts["x_B_m"]).to_numpy() * np.sin(psi) + (ts["y_A_m"] - ts["y_B_m"]).to_numpy() * np.cos(psi))
    approach = lateral[0] - lateral
    residual = s["intrusion_residual_m"]
    params = load_parameter_set(result.scenario["params"]) if params is None else params
    half_width = float(params["vehicles"]["struck"]["width_m"]) / 2
    seat = float(params["dummy"]["parts"]["spine"]["v_m"])
    out = {
        "delta_v_B_kmh": s["delta_v_B_kmh"],
        "t_max_crush_ms": 1e3 * float(ts["t_s"].to_numpy()[int(np.argmax(approach))]),
        "dynamic_crush_mm": 1e3 * float(np.max(approach)),
        "static_crush_mm": 1e3 * residual,
        "max_crush_cm": 1e2 * residual,
        "b_pillar_to_seat_centreline_cm": 1e2 * (s["residual_crush_B4_m"] - (half_width - seat)),
        "residual_crush_B4_mm": 1e3 * s["residual_crush_B4_m"],
        "face_crush_mm": 1e3 * s["max_crush_A_m"],
        "restitution": s["restitution"],
    }
    derived = accelerometer_crush_of(result)
    out["t_max_crush_accel_ms"] = derived["t_max_crush_ms"]
    out["dynamic_crush_accel_mm"] = derived["dynamic_crush_mm"]
    for key in (E_SI_kJ, "HIC36", "rib_deflection_mm", "P_head_AIS3", "P_torso_AIS3", "P_joint_AIS4"):
        out[key] = float(s.get(key, np.nan))
    out.update(struck_lateral_kinematics(result))
    out.update(barrier_and_yaw_kinematics(result))
    return {k: float(v) for k, v in out.items()}


#: Window [s] in which the first peak of the struck car's lateral CG acceleration is sought
#: (the NCAP tests' first spike comes at 6-7 ms; the target asks for it before 10 ms).
FIRST_PEAK_WINDOW_S = 0.010
#: Time [s] at which the lateral velocity is compared with its peak (the test's exchange is
#: "essentially over" by 50 ms).
EXCHANGE_END_S = 0.050
#: Filter class of the published NCAP pulse figures: the tests' sensor numbers are "CFC 60,
#: integrated from contact" (key rubble-camry, camry-side-comparison.md section 3) [-].
TEST_PULSE_CFC = 60
#: Zero acceleration put before first contact when a model pulse is filtered, as a test record
#: has its pre-impact part (NHTSA's films and records start 50 ms before contact) [s].
PRE_IMPACT_S = 0.05


def _at_rest_before(t_s: np.ndarray, channels: Mapping[str, np.ndarray]) -> tuple[int, np.ndarray, list[np.ndarray]]:
    """A model record as a test record is: :data:`PRE_IMPACT_S` of zeros put before first contact.

    The times and channels are checked (:func:`sidecrash.signals.time_series`, uniform sampling);
    returns the number of samples put before, the extended times [s] and channels."""
    from .signals import sampling_interval_s, time_series

    t, *values = time_series(t_s, channels, min_samples=2, size_suffix=".size")
    dt = sampling_interval_s(t)
    n_pre = int(round(PRE_IMPACT_S / dt))
    before = t[0] - dt * np.arange(n_pre, 0, -1)
    return n_pre, np.concatenate([before, t]), [np.concatenate([np.zeros(n_pre), x]) for x in values]


def filtered_as_recorded(t_s: np.ndarray, x: np.ndarray, cfc_class: int) -> np.ndarray:
    """A model channel filtered (SAE J211 CFC, :func:`sidecrash.signals.cfc_filter`) as a test
    record is: with :data:`PRE_IMPACT_S` of zeros before first contact, which are cut off again.

    Parameters
    ----------
    t_s : array
        Times from first contact [s], equally spaced.
    x : array
        The channel [any unit].
    cfc_class : int
        Channel frequency class [-].
    """
    from .signals import cfc_filter

    n_pre, t, (padded,) = _at_rest_before(t_s, {"x": x})
    return cfc_filter(t, padded, cfc_class)[n_pre:]


def _struck_side_sign(result) -> float:
    """+1 for a left-side impact, -1 for a right-side one: the sign that turns the struck car's
    lateral axis and heading into "away from the striking body" (as the simulation's set-up)."""
    return 1.0 if result.scenario["impact"]["side"] == "left" else -1.0


def _first_crossing_s(t_s: np.ndarray, v: np.ndarray, level: float) -> float:
    """First time [s] at which v reaches ``level``, interpolated linearly between the steps."""
    i = int(np.argmax(v >= level))
    if i == 0:
        return float(t_s[0])
    return float(t_s[i - 1] + (level - v[i - 1]) / (v[i] - v[i - 1]) * (t_s[i] - t_s[i - 1]))


def struck_lateral_kinematics(result) -> dict[str, float]:
    """Timing of the struck car's lateral motion, the NCAP side test's kinematic targets.

    The struck car's lateral CG velocity v(t) [m/s] (in its own axes, positive away from the
    struck side) and its rate a(t) [g] (central differences of v).

    Returns
    -------
    dict
        ``first_peak_g`` (largest a before :data:`FIRST_PEAK_WINDOW_S`), ``t_first_peak_ms``,
        ``first_peak_cfc60_g`` and ``t_first_peak_cfc60_ms`` (the same of a filtered CFC 60 as
        the tests' figures, :func:`filtered_as_recorded`),
        ``peak_delta_v_m_s`` (largest v), ``t_half_delta_v_ms`` (first time v reaches half of
        that), ``v50_over_peak`` (v at :data:`EXCHANGE_END_S` over the peak), ``v50_m_s`` (v
        there [m/s]; NaN if the run ends before) and
        ``t_separation_ms`` (the separation, or the end of the run when the cars still touch).
    """
    s, ts = result.summary, result.timeseries
    side = _struck_side_sign(result)
    t = ts["t_s"].to_numpy()
    psi = ts["psi_B_rad"].to_numpy()
    v = -side * (-np.sin(psi) * ts["vx_B_m_s"].to_numpy() + np.cos(psi) * ts["vy_B_m_s"].to_numpy())
    a = np.gradient(v, t) / G_ACCEL_m_s2
    early = t <= FIRST_PEAK_WINDOW_S
    i_peak = int(np.argmax(a[early]))
    a_test = filtered_as_recorded(t, a, TEST_PULSE_CFC)
    i_test = int(np.argmax(a_test[early]))
    peak = float(v.max())
    t_sep = s["t_sep_s"] if s["separated"] else s["t_final_s"]
    return {"first_peak_g": float(a[early][i_peak]), "t_first_peak_ms": 1e3 * float(t[early][i_peak]),
            "first_peak_cfc60_g": float(a_test[early][i_test]), "t_first_peak_cfc60_ms": 1e3 * float(t[early][i_test]),
            "peak_delta_v_m_s": peak, "t_half_delta_v_ms": 1e3 * _first_crossing_s(t, v, 0.5 * peak),
            "v50_over_peak": float(np.interp(EXCHANGE_END_S, t, v) / peak) if peak > 0 else float("nan"),
            "v50_m_s": _at_time(t, v, EXCHANGE_END_S),
            "t_separation_ms": 1e3 * float(t_sep)}


def _at_time(t_s: np.ndarray, x: np.ndarray, when_s: float) -> float:
    """x at ``when_s`` [s] by linear interpolation; NaN when the run ends before it (a value at
    a time the record does not reach is not extrapolated)."""
    if t_s[-1] < when_s - 1e-9:
        return float("nan")
    return float(np.interp(when_s, t_s, x))


#: Time [s] at which the tests' barrier Delta-V is read (NHTSA's records end at 150 ms).
BARRIER_DELTA_V_S = 0.150
#: Times [s] at which the tests' yaw of the struck car is read.
YAW_TIMES_S = (0.100, 0.150)


def barrier_and_yaw_kinematics(result) -> dict[str, float]:
    """The barrier's deceleration and the struck car's yaw, as the NCAP tests' figures give them.

    Time zero is first contact (the scenarios start touching, ``impact.initial_gap_m`` 0).

    Returns
    -------
    dict
        ``barrier_delta_v_150ms_m_s``: the striking body's longitudinal CG acceleration (its own
        axis, as an accelerometer on it) integrated to :data:`BARRIER_DELTA_V_S` [m/s], negative
        when it slows; ``barrier_peak_decel_cfc60_g`` and ``t_barrier_peak_decel_cfc60_ms``: the
        largest deceleration of that channel filtered CFC 60 (:func:`filtered_as_recorded`) [g]
        and its time [ms]; ``yaw_100ms_deg`` and ``yaw_150ms_deg``: the struck car's heading
        change at :data:`YAW_TIMES_S`, positive when its nose turns toward the striking body
        (toward the struck side) [deg]. A time the run does not reach gives NaN.
    """
    from .signals import integrate

    ts = result.timeseries
    side = _struck_side_sign(result)
    t = ts["t_s"].to_numpy()
    a = ts["a_long_A_m_s2"].to_numpy()
    decel = filtered_as_recorded(t, -a / G_ACCEL_m_s2, TEST_PULSE_CFC)
    i_peak = int(np.argmax(decel))
    psi = ts["psi_B_rad"].to_numpy()
    yaw = np.degrees(side * (psi - psi[0]))
    out = {"barrier_delta_v_150ms_m_s": _at_time(t, integrate(t, a), BARRIER_DELTA_V_S),
           "barrier_peak_decel_cfc60_g": float(decel[i_peak]), "t_barrier_peak_decel_cfc60_ms": 1e3 * float(t[i_peak])}
    for when in YAW_TIMES_S:
        out[f"yaw_{1e3 * when:.0f}ms_deg"] = _at_time(t, yaw, when)
    return out


#: Low-pass cut-off of the accelerations in the tests' crush derivation (fourth-order Butterworth,
#: forward and backward) [Hz].
ACCEL_CUTOFF_HZ = 100.0
#: Window [s] in which that derivation seeks the end of the closing phase.
ACCEL_WINDOW_S = (0.005, 0.200)
#: Without a zero of the closing speed, its minimum counts only when below this share of v0 [-].
ACCEL_MINIMUM_SHARE = 0.1


def accelerometer_crush(t_s: np.ndarray, a_barrier_m_s2: np.ndarray, a_struck_m_s2: np.ndarray, v0_m_s: float,
                        cutoff_hz: float | None = ACCEL_CUTOFF_HZ,
                        window_s: tuple[float, float] = ACCEL_WINDOW_S) -> dict[str, float]:
    """Time and depth of the largest crush of a side MDB test as derived from two CG accelerometers.

    The derivation by which the five NCAP tests' published times of maximum crush (59-92 ms) and
    dynamic crushes (488-554 mm) were obtained from NHTSA's signals (key crashvlm,
    ``src/crashvlm/data/sensors.py``, function ``side_mdb``, read, not copied): the barrier's
    acceleration along its own axis and the struck car's lateral acceleration in its own axes are
    low-pass filtered and integrated; the barrier starts at the test's recorded speed v0; the
    closing speed is w(t) = v_barrier(t) - v_struck(t). The end of the closing phase t_c is the
    first zero of w after ``window_s[0]`` (interpolated), or else, when w stays positive, the time
    of its minimum within the window if that is at most :data:`ACCEL_MINIMUM_SHARE` v0; the
    dynamic crush is the integral of w from 0 to t_c.

    The recorded speed of a crabbed barrier is its travel speed, while its axis carries only
    v0 cos(crab) of it: the derived closing speed exceeds the true one by v0 (1 - cos crab)
    (1.87 m/s for the NCAP MDB), so t_c is not the time of the largest crush but the time at
    which the CGs open at that speed (or open fastest), and the crush grows by that speed times
    t_c. This function applies the derivation as it was applied to the tests, so that the
    model is compared like with like.

    Parameters
    ----------
    t_s : array
        Times from first contact [s], equally spaced.
    a_barrier_m_s2 : array
        The barrier's acceleration along its own axis, positive forward [m/s^2].
    a_struck_m_s2 : array
        The struck car's lateral acceleration in its own axes, positive away from the barrier
        [m/s^2].
    v0_m_s : float
        The barrier's recorded speed [m/s].
    cutoff_hz : float or None
        Low-pass cut-off [Hz] (None: unfiltered); the filter runs over a record with
        :data:`PRE_IMPACT_S` of zero acceleration before first contact.
    window_s : (float, float)
        Where the end of the closing phase is sought [s]; it ends at the record's end if that
        comes first.

    Returns
    -------
    dict
        ``t_max_crush_ms`` [ms] and ``dynamic_crush_mm`` [mm] (NaN when the closing speed stays
        above the share), ``rule`` (1: zero of w, 2: minimum of w, 0: neither) and
        ``closing_min_m_s``, the least w in the window [m/s].
    """
    from .signals import integrate

    n_pre, t, (a_b, a_s) = _at_rest_before(t_s, {"a_barrier_m_s2": a_barrier_m_s2, "a_struck_m_s2": a_struck_m_s2})
    if cutoff_hz is not None:
        from scipy.signal import butter, filtfilt  # here, not at import

        num, den = butter(4, cutoff_hz / (0.5 / float(t[1] - t[0])))
        a_b, a_s = filtfilt(num, den, a_b), filtfilt(num, den, a_s)
    t, a_b, a_s = t[n_pre:], a_b[n_pre:], a_s[n_pre:]
    w = integrate(t, a_b, v0_m_s) - integrate(t, a_s)
    inside = (t > window_s[0]) & (t <= window_s[1])
    crossing = np.flatnonzero(inside & (w <= 0.0))
    least = float(np.min(w[inside])) if inside.any() else float("nan")
    if crossing.size:
        i = int(crossing[0])
        t_c = float(t[i - 1] + (t[i] - t[i - 1]) * w[i - 1] / (w[i - 1] - w[i])) if w[i - 1] != w[i] else float(t[i])
        rule = 1.0
    elif inside.any() and least <= ACCEL_MINIMUM_SHARE * v0_m_s:
        t_c = float(t[inside][int(np.argmin(w[inside]))])
        rule = 2.0
    else:
        return {"t_max_crush_ms": float("nan"), "dynamic_crush_mm": float("nan"), "rule": 0.0,
                "closing_min_m_s": least}
    before = t < t_c
    t_in = np.concatenate([t[before], [t_c]])
    w_in = np.concatenate([w[before], [float(np.interp(t_c, t, w))]])
    crush = float(integrate(t_in, w_in)[-1])  # the closing speed integrated to t_c
    return {"t_max_crush_ms": 1e3 * t_c, "dynamic_crush_mm": 1e3 * crush, "rule": rule, "closing_min_m_s": least}


def accelerometer_crush_of(result) -> dict[str, float]:
    """:func:`accelerometer_crush` of a simulation: the striking body's longitudinal CG acceleration,
    the struck car's lateral CG acceleration (both in their own axes) and the striking speed of
    the scenario (a barrier's travel speed)."""
    ts = result.timeseries
    side = _struck_side_sign(result)
    return accelerometer_crush(ts["t_s"].to_numpy(), ts["a_long_A_m_s2"].to_numpy(),
                               -side * ts["a_lat_B_m_s2"].to_numpy(),
                               float(result.scenario["striking"]["speed_kmh"]) * KMH_TO_M_S)


def _with_face_factor(scenario: Scenario, factor: float) -> Scenario:
    """The scenario with the striking car's zone characteristics (and a honeycomb face's crush
    strengths) scaled by ``factor``."""
    params = copy.deepcopy(load_parameter_set(scenario["params"]))
    striking = params["vehicles"]["striking"]
    for zone in striking["zones"]:
        for key in ("k1_N_per_m6", "k2_N_per_m4", "k3_N_per_m2"):
            zone[key] = factor * zone.get(key, 0.0)
    for layer in striking.get("face", {}).get("layers", ()):
        layer["strength_Pa"] = factor * layer["strength_Pa"]
    return scenario.replace(params=params)


def _is_stand_in(scenario: Scenario) -> bool:
    """Whether the scenario's barrier face is a stand-in (a striking front without a published
    honeycomb face, :mod:`sidecrash.barrier`)."""
    return "face" not in load_parameter_set(scenario["params"])["vehicles"]["striking"]


def side_test_comparison(tests: Sequence[Mapping[str, Any]], published: Mapping[str, Any] | None = None,
                         face_factors: Sequence[float] = (0.5, 2.0)) -> pd.DataFrame:
    """Model quantities of the standard side tests beside the published figures.

    Parameters
    ----------
    tests : sequence of mappings
        Each ``{"name": <key of the published tests>, "scenario": <scenario file>}``.
    published : mapping, optional
        From :func:`load_published` (default: the bundled figures).
    face_factors : pair of float
        Stiffness factors of the stand-in barrier face for the sensitivity runs [-].

    Returns
    -------
    pandas.DataFrame
        One row per test and quantity, columns :data:`COMPARISON_COLUMNS`; the published
        columns are NaN (and ``within_range`` is NaN) where no figure was at hand.
    """
    published = load_published() if published is None else published
    names = [test.get("name") if isinstance(test, Mapping) else None for test in tests]
    # Every test is checked before the first one is simulated.
    if not (len(face_factors) == 2 and all(isinstance(f, (int, float)) and f > 0 for f in face_factors)):
        raise InputError("side_tests.face_factors", list(face_factors), "two positive stiffness factors, e.g. [0.5, 2.0]")
    for i, name in enumerate(names):
        if name not in published["tests"]:
            raise InputError(f"side_tests.tests[{i}].name", name, "one of: " + ", ".join(published["tests"]))
    rows = []
    for test, name in zip(tests, names):
        scenario = Scenario.from_yaml(test["scenario"])
        stand_in = _is_stand_in(scenario)
        base = model_quantities(simulate(scenario))
        low, high = (model_quantities(simulate(_with_face_factor(scenario, f))) for f in face_factors)
        figures = published["tests"][name]["quantities"]
        for quantity, (unit, meaning) in QUANTITIES.items():
            ref = figures.get(quantity, {})
            value = base[quantity]
            spread = max(abs(low[quantity] - value), abs(high[quantity] - value))
            if any(math.isnan(x) for x in (value, low[quantity], high[quantity])):
                pct = math.nan  # a variant without the quantity (a derivation that finds no end)
            else:
                pct = 100.0 * spread / abs(value) if value != 0 else (0.0 if spread == 0 else math.inf)
            lo, hi = float(ref.get("low", np.nan)), float(ref.get("high", np.nan))
            within = float(lo <= value <= hi) if not (np.isnan(lo) or np.isnan(hi) or np.isnan(value)) else np.nan
            rows.append({
                "test": name, "quantity": quantity, "unit": unit, "model": value,
                "model_face_half": low[quantity], "model_face_double": high[quantity],
                "face_sensitivity_pct": pct, "stand_in_sensitive": bool(stand_in and not pct <= FACE_SENSITIVE_PCT),
                "published_low": lo, "published_high": hi, "published_mean": float(ref.get("mean", np.nan)),
                "within_range": within,
                "source": ref.get("source", "no published figure at hand"),
                "note": (ref.get("note", "") + "; " if ref.get("note") else "") + f"model: {meaning}",
            })
    return pd.DataFrame.from_records(rows, columns=list(COMPARISON_COLUMNS))


def write_side_test_comparison(tests: Sequence[Mapping[str, Any]], output: str | Path,
                               face_factors: Sequence[float] = (0.5, 2.0), published: str | Path | None = None) -> Path:
    """Write :func:`side_test_comparison` as CSV (atomically)."""
    table = side_test_comparison(tests, load_published(published), face_factors)
    return atomic_write_csv(output, table)
