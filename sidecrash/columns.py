"""The results' vocabulary: column names, their units and the status values.

Every table that sidecrash writes (the per-collision summary, the study's gathered
``simulations.parquet``, the crash-test metrics, the fits) names its columns with these
constants, and every reader (the fits, the plots, the report) imports them from here, so a
column is spelled once.  A column's unit is part of its name (``E_SI_kJ``, ``t_END_s``,
``rib_deflection_mm``); :func:`unit_of` reads it back.

See ``docs/glossary.md`` for the symbols behind the names.
"""
from __future__ import annotations

import re
from typing import Any

import pandas as pd

__all__ = [
    "ID_COLUMN", "CHUNK_COLUMN", "SCENARIO_COLUMN", "STATUS_COLUMN", "ERROR_COLUMN", "NOTES_COLUMN",
    "STATUS_OK", "STATUS_FAILED",
    "E_SI_kJ", "E_SI_EQ23_kJ", "E_KB0_kJ", "E_KB_END_kJ", "E_KB_STAR_kJ", "W_DA_kJ", "W_DB_kJ", "W_DAB_kJ",
    "IMPACT_ENERGY_kJ", "UNIT_SUFFIXES", "unit_of", "ok_rows",
    "PLACEHOLDERS", "COLUMN_GROUPS", "OUTPUT_FILES", "output_file", "describe_column", "columns_markdown",
]

# ---------------------------------------------------------------------------------------------
# Row identity and status
# ---------------------------------------------------------------------------------------------

#: Scenario id (12 hex digits of the SHA-256 of the canonical scenario JSON).
ID_COLUMN = "scenario_id"

#: Index of the study chunk a row was simulated in.
CHUNK_COLUMN = "chunk"

#: The scenario's canonical JSON (re-simulate a row with ``Scenario.from_dict``).
SCENARIO_COLUMN = "scenario_json"

#: Status of a row (a simulation, a crash test, a fit) and the message of a failed one.
STATUS_COLUMN, ERROR_COLUMN = "status", "error"

#: Status of a row that succeeded and of one that failed.
STATUS_OK, STATUS_FAILED = "ok", "failed"

#: Free-text notes on how a row's values were found.
NOTES_COLUMN = "notes"

# ---------------------------------------------------------------------------------------------
# Energy balance (paper sect. 2.5, eqs. 2 and 20-23) [kJ]
# ---------------------------------------------------------------------------------------------

#: Side impact energy E_SI (eq. 2) and the same from the balance of eq. 23 [kJ].
E_SI_kJ, E_SI_EQ23_kJ = "E_SI_kJ", "E_SI_eq23_kJ"

#: Struck car's kinetic energy at t = 0 and at t_END, and its change E_KB* [kJ].
E_KB0_kJ, E_KB_END_kJ, E_KB_STAR_kJ = "E_KB0_kJ", "E_KB_END_kJ", "E_KB_star_kJ"

#: Deformation work of the striking car, of the struck car and of both at t_END [kJ].
W_DA_kJ, W_DB_kJ, W_DAB_kJ = "W_DA_kJ", "W_DB_kJ", "W_DAB_kJ"

#: Striking car's kinetic energy at impact, m_A v_A^2 / 2 (the grid's energy axis) [kJ].
IMPACT_ENERGY_kJ = "impact_energy_kJ"

# ---------------------------------------------------------------------------------------------
# Units from names
# ---------------------------------------------------------------------------------------------

#: Name suffix -> unit, longest suffix first where two share an ending.
UNIT_SUFFIXES: dict[str, str] = {
    "_kJ": "kJ", "_J": "J", "_kN": "kN", "_N": "N", "_kmh": "km/h", "_m_s2": "m/s^2", "_m_s": "m/s",
    "_rad_s2": "rad/s^2", "_rad_s": "rad/s", "_mm": "mm", "_m": "m", "_kg_m2": "kg m^2", "_kg": "kg",
    "_deg": "deg", "_rad": "rad", "_ms": "ms", "_s": "s", "_g": "g",
    "_N_per_m": "N/m", "_N_s_per_m": "N s/m", "_s_per_m": "s/m",
}

_SUFFIX_RE = re.compile("(" + "|".join(re.escape(s) for s in sorted(UNIT_SUFFIXES, key=len, reverse=True)) + ")$")


def unit_of(column: str) -> str | None:
    """The unit of a column, read from its name's suffix (``"W_DB_B3_kJ"`` -> ``"kJ"``), or
    ``None`` for a dimensionless or text column (``"restitution"``, ``"status"``)."""
    match = _SUFFIX_RE.search(column)
    return UNIT_SUFFIXES[match.group(1)] if match else None


def ok_rows(frame: pd.DataFrame) -> pd.DataFrame:
    """The rows of ``frame`` whose status is :data:`STATUS_OK` (all rows of a table that has
    no status column, such as one simulation's summary)."""
    if STATUS_COLUMN not in frame.columns:
        return frame
    return frame.loc[frame[STATUS_COLUMN] == STATUS_OK]


def is_ok(row: Any) -> bool:
    """Whether one row (a mapping or a pandas Series) has status :data:`STATUS_OK`."""
    return row.get(STATUS_COLUMN, STATUS_OK) == STATUS_OK


# ---------------------------------------------------------------------------------------------
# The dictionary of every output column (docs/columns.md is generated from it)
# ---------------------------------------------------------------------------------------------

#: Placeholders of the column patterns of :data:`COLUMN_GROUPS` and what they match.
PLACEHOLDERS: dict[str, tuple[str, str]] = {
    "<zone>": (r"B\d+", "a struck-car side zone, B1 (front) ... B7 (rear)"),
    "<n>": (r"\d+", "an AIS level (2, 3, 4) or a polynomial order"),
    "<region>": (r"(?:head|torso|abdomen|pelvis|joint)",
                 "a body region of sidecrash.regions (head, torso, abdomen, pelvis) or joint (eq. 28: head or torso)"),
    "<solid>": (r"[a-z][a-z0-9_]*", "a part, link or contact of the parameter set's dummy (dummy.parts, dummy.links: "
                                    "head, spine, rib, abdomen, pelvis, panel_thorax, ...; thorax_padding, head_window, ...)"),
    "<height>": (r"(?:head|thorax|abdomen|pelvis)", "a body region's height on the side: head, thorax, abdomen, pelvis"),
    "<criterion>": (r"(?:HIC36|rib_deflection_mm|abdominal_force_N|pubic_symphysis_force_N)",
                    "an FMVSS 214 criterion: HIC36, rib_deflection_mm, abdominal_force_N, pubic_symphysis_force_N"),
    "<car>": (r"[AB]", "car A (striking) or car B (struck)"),
    "<key>": (r"[a-z][a-z0-9_]*\.[a-z][a-z0-9_]*", "a dotted scenario key of the condition (striking.speed_kmh ...)"),
    "<input>": (r"[a-z][a-z0-9_]*", "an uncertain input's name (sidecrash/data/uncertainty/*.yaml)"),
    "<output>": (r"[A-Za-z][A-Za-z0-9_]*", "an output column of the same table"),
}

#: Column groups: name -> {column pattern: meaning}. A pattern is a column name or a name with
#: placeholders of :data:`PLACEHOLDERS`; the unit is the name's suffix (:func:`unit_of`).
COLUMN_GROUPS: dict[str, dict[str, str]] = {
    "row identity": {
        ID_COLUMN: "scenario id: 12 hex digits of the SHA-256 of the canonical scenario JSON",
        CHUNK_COLUMN: "index of the study chunk the row was simulated in",
        STATUS_COLUMN: f"'{STATUS_OK}' or '{STATUS_FAILED}' (a failed row keeps its inputs, its summary is NaN)",
        ERROR_COLUMN: "the exception's type and text of a failed row (empty when ok)",
        SCENARIO_COLUMN: "the scenario as canonical JSON: Scenario.from_dict(json.loads(...)) re-simulates the row",
    },
    "study inputs": {
        "striking_speed_kmh": "striking car's speed v_A",
        "striking_mass_kg": "striking car's mass m_A",
        "struck_mass_kg": "struck car's mass m_B",
        "offset_m": "impact point along car B from the middle of its side, + forward",
        "angle_deg": "angle between the cars' headings (90: perpendicular)",
        "road_friction": "tyre-road friction coefficient",
        IMPACT_ENERGY_kJ: "striking car's kinetic energy at impact, m_A v_A^2 / 2 (the grid's energy axis)",
        "striking_class": "vehicle class (parameter set) of the striking car A (empty: the base scenario's params)",
        "struck_class": "vehicle class (parameter set) of the struck car B and its dummy (empty: the base scenario's params)",
    },
    "class fits": {
        "region": "body region of the curve",
        "ais_level": "AIS level n of the curve P(AIS n+)",
        "class_column": "the grid's class column grouped by: striking_class or struck_class",
        "model": "pooled, per_class, class_covariate (intercept shift d per class) or class_slopes (a, b per class)",
        "class": "the vehicle class of a per-class or covariate row (empty for the pooled and model rows)",
        "n": "collisions fitted",
        "a": "intercept of eq. 27 [-]",
        "b": "slope of eq. 27 [1/kJ]",
        "se_a": "standard error of a [-]",
        "se_b": "standard error of b [1/kJ]",
        "d": "the class's intercept shift of the covariate model (the reference class: 0) [-]",
        "se_d": "standard error of d [-]",
        "E_SI_data_min_kJ": "lowest E_SI of the fitted collisions", "E_SI_data_max_kJ": "highest E_SI of the fitted collisions",
        "E50_kJ": "E_SI of a 50 % risk on the row's curve, -a / b (may lie beyond the data)",
        "deviance": "deviance of the binomial GLM (quasi-likelihood on fractional risks)",
        "dispersion": "Pearson dispersion phi of the GLM",
        "F": "quasi-likelihood F statistic of the model against the pooled curve",
        "df_num": "numerator degrees of freedom of F", "df_den": "denominator degrees of freedom of F",
        "p_value": "p value of F",
        "QAIC": "quasi-AIC of the model", "QAIC_pooled": "quasi-AIC of the pooled curve",
        "one_curve_enough": "1 when the pooled curve is enough (p_value >= 0.05), else 0",
        "dP_max": "largest risk difference between a class's curve and the pooled curve over that class's energies [-]",
        STATUS_COLUMN: "fitted or not_fitted",
        "reason": "why a row is not fitted (empty when fitted)",
    },
    "plateau fits": {
        "region": "body region of the curve",
        "ais_level": "AIS level n of the curve P(AIS n+)",
        "a": "intercept of the plateau logit P = c / (1 + exp(-(a + b E_SI))) [-]",
        "b": "slope of the plateau logit [1/kJ]",
        "c": "upper plateau (ceiling) of the risk, 0 < c <= 1 (1: eq. 27) [-]",
        "se_a": "robust standard error of a [-]", "se_b": "robust standard error of b [1/kJ]",
        "se_c": "robust standard error of c (empty when c sits on its bound 1) [-]",
        "n": "collisions fitted",
        "deviance": "binomial deviance of the plateau fit (quasi-likelihood on fractional risks)",
        "deviance_eq27": "binomial deviance of eq. 27 on the same collisions",
        "dispersion": "Pearson dispersion phi of the plateau fit",
        "F": "quasi-likelihood F statistic of the plateau against eq. 27 (1 numerator degree of freedom)",
        "p_value": "p value of F",
        "QAIC": "quasi-AIC of the plateau fit", "QAIC_eq27": "quasi-AIC of eq. 27 (the same dispersion)",
        "E_SI_min_kJ": "lower bound of the fit interval", "E_SI_max_kJ": "upper bound of the fit interval",
        "E_SI_data_min_kJ": "lowest E_SI of the fitted collisions", "E_SI_data_max_kJ": "highest E_SI of the fitted collisions",
        "dP_max": "largest risk difference between the plateau curve and eq. 27 over the data span [-]",
        STATUS_COLUMN: "plateau (c < 1 and p_value < 0.05), eq27 (the plateau adds nothing) or not_fitted: why",
    },
    "batch inputs": {
        "striking_speed_kmh": "striking car's speed v_A",
        "striking_mass_kg": "striking car's mass m_A as the run used it (a null mass: the parameter set's)",
        "struck_speed_kmh": "struck car's speed v_B",
        "struck_mass_kg": "struck car's mass m_B as the run used it (a null mass: the parameter set's)",
        "offset_m": "impact point along car B from the middle of its side, + forward",
        "angle_deg": "angle between the cars' headings (90: perpendicular)",
        "road_friction": "tyre-road friction coefficient",
    },
    "run summary": {
        "E_K<car>0_kJ": "kinetic energy of car A / B at first contact (eq. 1)",
        "E_K<car>_END_kJ": "kinetic energy of car A / B at t_END (E_KA*, E_KB* of eq. 1)",
        "E_K<car>_final_kJ": "kinetic energy of car A / B at the end of the run",
        E_SI_kJ: "side impact energy E_SI = E_KB* + W_DB (eq. 2) at t_END",
        E_SI_EQ23_kJ: "E_SI from the works of eq. 23 (force times crush rate) instead of the power route",
        "E_R_kJ": "remainder closing the energy balance of eq. 1 at t_END (numerical and model error)",
        "E_R_final_kJ": "the same remainder at the end of the run",
        "E_R_eq23_kJ": "remainder with the works of eq. 23, at t_END",
        "E_R_eq23_final_kJ": "remainder with the works of eq. 23, at the end of the run",
        W_DA_kJ: "deformation work of car A's front at t_END (power route)",
        W_DB_kJ: "deformation work of car B's side at t_END (power route)",
        "W_DA_eq23_kJ": "W_DA from eq. 23",
        "W_DB_eq23_kJ": "W_DB from eq. 23",
        "W_D<car>_final_kJ": "deformation work of car A / B at the end of the run",
        "W_DB_<zone>_kJ": "deformation work of struck zone s at t_END (W_DBs of eqs. 24-26)",
        "W_DB_<zone>_eq23_kJ": "the same from eq. 23",
        "W_DAB_residual_kJ": "W_DA + W_DB less the work of the contact forces on the relative motion (zero for an exact split)",
        "W_TAB_kJ": "work of the inter-body friction at t_END",
        "W_TAB_final_kJ": "work of the inter-body friction at the end of the run",
        "W_F<car>_kJ": "work of car A's / B's tyre forces at t_END",
        "W_F<car>_final_kJ": "work of car A's / B's tyre forces at the end of the run",
        "HIC36": "head injury criterion, 36 ms window (eq. 18)",
        "HIC36_t<n>_s": "start (t1) and end (t2) of the HIC36 window",
        "rib_deflection_mm": "largest rib deflection of the torso (eq. 20)",
        "P_<region>_AIS<n>": "risk of an AIS n+ injury, a fraction 0..1 (ES-2re curves, eqs. 21-22; joint: eq. 28)",
        "P_NCAP_<region>": "NCAP 2011+ ES-2re risk of the region's AIS3+ injury, a fraction 0..1 (coefficients of a "
                           "secondary source, docs/references.md key NCAP2008)",
        "P_NCAP_joint": "NCAP joint probability 1 - prod(1 - P_NCAP_<region>) over head, torso, abdomen, pelvis",
        "FMVSS214_<criterion>_pass": "1 when the criterion is within its FMVSS 214 limit (44 mm, 2.5 kN, 6 kN; HIC36 "
                                     "1000, not confirmed from a 214 source), else 0",
        "FMVSS214_pass": "1 when all four FMVSS 214 criteria pass, else 0",
        "VC_m_s": "peak viscous criterion of the rib module (ECE R95 constants)",
        "abdominal_force_N": "peak abdominal force (the abdomen's load cells)",
        "pubic_symphysis_force_N": "peak pubic symphysis force",
        "peak_a_T12_g": "peak resultant acceleration of the spine at T12",
        "max_intrusion_<height>_m": "largest intrusion of the inner side surface at the region's height",
        "peak_intrusion_rate_<height>_m_s": "largest intrusion speed at the region's height",
        "intrusion_residual_m": "residual crush of the compartment zones: dynamic crush less the recovery (also while in contact)",
        "residual_crush_<zone>_m": "residual crush of struck zone s: its largest crush less its recovery",
        "v_<solid>_contact_m_s": "closing speed of a dummy contact (padding, window) at its first touch",
        "delta_v_<car>_kmh": "change of speed of car A / B at separation (Delta-V)",
        "intrusion_dynamic_m": "largest crush of the compartment zones (B3-B5)",
        "intrusion_permanent_m": "permanent crush of the compartment zones after separation",
        "max_crush_A_m": "largest crush of car A's front",
        "max_crush_B_m": "largest crush of car B's side",
        "max_crush_<zone>_m": "largest crush of struck zone s",
        "permanent_crush_<zone>_m": "permanent crush of struck zone s (after elastic recovery)",
        "peak_a_<solid>_g": "peak resultant acceleration of a dummy part",
        "peak_contact_force_kN": "largest resultant contact force between the cars",
        "contact_force_at_end_kN": "contact force still acting at the end of the run (0 when separated)",
        "peak_door_force_<solid>_N": "largest force of the door (its inner panel) on the dummy at that height",
        "restitution": "effective restitution: normal relative speed at E_k(t_END), separation over approach [-]",
        "separated": "1 when the cars separated within the run, else 0",
        "zone_bottomed_out": "1 when a zone reached its crush limit, else 0",
        "t_END_s": "end of compression t_END (closing speed at the contact point zero)",
        "t_contact_s": "first contact",
        "t_sep_s": "separation (no pair carries force after t_END)",
        "t_extension_s": "time the run was extended past t_max_s",
        "t_final_s": "end of the run",
        "t_<solid>_contact_s": "first touch of a dummy contact (padding, window)",
    },
    "run summary file": {
        "collision": "whether the cars touched (false: no crush; the risks are then not a collision's)",
        "scenario": "the scenario simulated (a mapping; re-simulates the run)",
        "provenance": "version, git commit and state, scenario hash, parameter set and hash, package versions",
    },
    "time histories": {
        "t_s": "time since first contact",
        "x_<car>_m": "x of car A's / B's centre of gravity (ground frame)",
        "y_<car>_m": "y of car A's / B's centre of gravity",
        "xO_<car>_m": "x of the origin of car A's / B's frame (centre of its outline)",
        "yO_<car>_m": "y of the origin of car A's / B's frame",
        "psi_<car>_rad": "heading of car A / B (eq. 3)",
        "vx_<car>_m_s": "x velocity of car A's / B's centre of gravity",
        "vy_<car>_m_s": "y velocity of car A's / B's centre of gravity",
        "omega_<car>_rad_s": "yaw rate of car A / B",
        "ax_<car>_m_s2": "x acceleration of car A's / B's centre of gravity",
        "ay_<car>_m_s2": "y acceleration of car A's / B's centre of gravity",
        "alpha_<car>_rad_s2": "yaw acceleration of car A / B",
        "a_long_<car>_m_s2": "longitudinal acceleration of car A / B (its own frame)",
        "a_lat_<car>_m_s2": "lateral acceleration of car A / B (its own frame)",
        "Fx_contact_B_N": "x component of the contact force on car B",
        "Fy_contact_B_N": "y component of the contact force on car B",
        "F_contact_N": "resultant contact force F_k",
        "Fn_contact_N": "normal component of the contact force",
        "v_close_E_m_s": "closing speed of the cars at the contact point E",
        "xE_m": "x of the contact point E_k",
        "yE_m": "y of the contact point E_k",
        "c_<zone>_m": "deformation depth c_Bs of struck zone s (eq. 24)",
        "R_<zone>_N": "normal force R_Bs of struck zone s (eq. 10)",
        "W_DB_<zone>_kJ": "deformation work of struck zone s so far",
        "W_DB_<zone>_eq23_kJ": "the same from eq. 23",
        "E_K<car>_kJ": "kinetic energy of car A / B",
        W_DA_kJ: "deformation work of car A so far",
        W_DB_kJ: "deformation work of car B so far",
        "W_DA_eq23_kJ": "W_DA from eq. 23",
        "W_DB_eq23_kJ": "W_DB from eq. 23",
        "W_TAB_kJ": "inter-body friction work so far",
        "W_F<car>_kJ": "tyre work of car A / B so far",
        "E_R_kJ": "remainder of the energy balance (eq. 1)",
        "E_R_eq23_kJ": "remainder with the works of eq. 23",
        "u_<solid>_m": "dummy part's position along car B (car-B frame)",
        "v_<solid>_m": "dummy part's position across car B (car-B frame)",
        "v_Bc_<solid>_m": "inner side surface at the region's height (car-B frame)",
        "a_<solid>_g": "resultant acceleration of a dummy part (eq. 19)",
        "force_<solid>_N": "force of a dummy link (spring-damper or contact), + in compression",
        "door_force_<solid>_N": "force of the door's inner panel on the dummy at that height",
        "rib_deflection_mm": "rib deflection: the rib relative to the spine (eq. 20)",
        "abdominal_force_N": "abdominal force (the abdomen's load cells)",
        "pubic_symphysis_force_N": "pubic symphysis force",
        "VC_m_s": "viscous criterion of the rib module (ECE R95 constants)",
        "a_T12_g": "resultant acceleration of the spine at T12",
    },
    "risk coefficients": {
        "region": "body region of the curve (head, torso)",
        "ais_level": "AIS level n of the curve P(AIS n+)",
        "a": "intercept of eq. 27, P = exp(a + b E_SI) / (1 + exp(a + b E_SI)) [-]",
        "b": "slope of eq. 27 [1/kJ]",
        "se_a": "standard error of a [-]",
        "se_b": "standard error of b [1/kJ]",
        "cov_ab": "covariance of a and b [1/kJ]",
        "a_ci_low": "lower end of a's confidence interval", "a_ci_high": "upper end of a's confidence interval",
        "b_ci_low": "lower end of b's confidence interval [1/kJ]", "b_ci_high": "upper end of b's confidence interval [1/kJ]",
        "n": "scenarios (or crash tests) fitted",
        "deviance": "deviance of the binomial GLM (quasi-likelihood on fractional risks)",
        "E_SI_min_kJ": "lower end of the fit interval", "E_SI_max_kJ": "upper end of the fit interval",
        "E_SI_data_min_kJ": "lowest E_SI of the fitted scenarios: the curve is drawn and used from here",
        "E_SI_data_max_kJ": "highest E_SI of the fitted scenarios: the curve is drawn and used up to here",
        STATUS_COLUMN: "crash-test fit: fitted, too_few_tests or failed",
        "reason": "crash-test fit: why a curve is not fitted (empty when fitted)",
    },
    "Table 6": {
        "delta_v_kmh": "struck car's change of speed Delta-V",
        "struck_mass_kg": "struck car's mass m_B",
        E_KB_STAR_kJ: "E_KB* = m_B Delta-V^2 / 2",
        W_DB_kJ: "W_DB from the study's fitted W_DB(E_KB*) (NaN beyond the fit's data)",
        E_SI_kJ: "E_SI = E_KB* + W_DB (eq. 2)",
        "P_<region>_AIS<n>": "risk from the fitted eq.-27 curve (joint: eq. 28) as a fraction; NaN beyond the model data",
        "W_DB_fit_struck_mass_kg": "struck mass of the scenarios the W_DB(E_KB*) fit used",
        "W_DB_fit_c<n>": "coefficient c_n of W_DB = sum c_n E_KB*^n [kJ^(1-n)]",
        "W_DB_fit_n": "scenarios of the W_DB(E_KB*) fit",
        "extrapolated": "E_KB* or E_SI outside the model data (no value unless extrapolation was asked for)",
        "note": "why a row has no value (empty otherwise)",
    },
    "Table 5": {
        "experiment": "crash test (name of its entry)",
        "source": "where the test's data come from",
        "struck_mass_kg": "struck car's test mass",
        E_SI_kJ: "crash test's E_SI (eq. 2)",
        E_KB_STAR_kJ: "crash test's E_KB*",
        W_DB_kJ: "crash test's W_DB",
        W_DA_kJ: "crash test's W_DA (only from a table of derived metrics)",
        W_DAB_kJ: "crash test's W_DA + W_DB",
        "model_struck_mass_kg": "struck mass of the study scenarios compared",
        "model_n_scenarios": "study scenarios compared",
        "model_E_SI_min_kJ": "lowest E_SI of the compared scenarios",
        "model_E_SI_max_kJ": "highest E_SI of the compared scenarios",
        "model_E_KB_star_kJ": "the model's E_KB* at the test's E_SI",
        "model_W_DB_kJ": "the model's W_DB at the test's E_SI",
        "model_W_DA_kJ": "the model's W_DA at the test's E_SI",
        "model_W_DAB_kJ": "the model's W_DA + W_DB at the test's E_SI",
        "diff_E_KB_star_kJ": "model less test, E_KB*",
        "diff_W_DB_kJ": "model less test, W_DB",
        "diff_W_DAB_kJ": "model less test, W_DA + W_DB",
        "method": "how the model values were found",
        NOTES_COLUMN: "caveats of the row",
    },
    "crash tests": {
        "experiment": "name of the crash-test entry (config experiments.tests)",
        "entry": "index of the entry in the config",
        "row": "row of the entry's table (a metrics table) or 0",
        "input_kind": "what the entry read: ev5, uds, isomme or a metrics table",
        "input_path": "the file or folder read",
        STATUS_COLUMN: f"'{STATUS_OK}' or '{STATUS_FAILED}'",
        ERROR_COLUMN: "why a test failed (empty when ok)",
        "source": "provenance of the row",
        "test_no": "NHTSA test number",
        "struck_vehicle_no": "VEHNO of the struck vehicle",
        "struck_mass_kg": "test mass of the struck vehicle (VEHTWT)",
        E_SI_kJ: "side impact energy, eq. 2",
        E_KB0_kJ: "kinetic energy of the struck car at t = 0",
        E_KB_END_kJ: "kinetic energy of the struck car at t_END",
        W_DB_kJ: "deformation work of the struck side at t_END",
        W_DA_kJ: "deformation work of the striking car's front at t_END (only from a table of derived metrics)",
        "crush_elastic_fraction": "elastic share used to turn permanent into dynamic crush",
        "crush_width_m": "width of the crush profile",
        "crush_centre_u_m": "centre of the crush profile along the car",
        "delta_v_B_kmh": "struck-car lateral Delta-V (peak)",
        "delta_v_B_long_kmh": "struck-car longitudinal Delta-V (peak), information only",
        "t_END_s": "end of compression (see t_END_method)",
        "kinematics_cfc": "CFC filter class of the vehicle accelerations",
        "HIC36": "HIC36 of the resultant head acceleration",
        "HIC36_t<n>_s": "start (t1) and end (t2) of the HIC36 window",
        "rib_deflection_mm": "maximum rib deflection",
        "P_<region>_AIS<n>": "the dummy's measured loads through the ES-2re risk curves, a fraction",
        "test_configuration": "TSTCFN of the test",
        "vehicle": "free description of the struck vehicle",
        "seat": "occupant seat code",
        "dummy_type": "dummy family",
        "W_DB_method": "method of W_DB: profile, crash3, none",
        "W_DB_params": "parameter set whose zones gave W_DB (profile method)",
        "crush_source": "where the crush profile came from",
        "t_END_method": "method of t_END: max_lateral_velocity, given",
        "kinematics_channels": "curves used for the struck-car kinematics",
        NOTES_COLUMN: "skipped metrics and caveats",
    },
    "reference marks": {
        "id": "mark id (sidecrash/data/literature_reference_points.yaml)",
        "reference": "number of the paper's reference",
        "label": "legend text (says it is not a measurement)",
        "mark": "point or interval",
        "quantity": "head, torso or joint risk",
        "ais_level": "AIS level of the risk",
        "panel_region": "the figure whose panel shows the mark (head: Fig. 19, torso: Fig. 18)",
        "E_SI_low_kJ": "lower end of the mark's E_SI", "E_SI_high_kJ": "upper end of the mark's E_SI",
        "risk_low": "lower end of the cited risk (fraction)", "risk_high": "upper end of the cited risk (fraction)",
        "conversion_method": "how the cited quantity became an E_SI",
        "E_KB_star_low_kJ": "lower E_KB* of the conversion", "E_KB_star_high_kJ": "upper E_KB* of the conversion",
        "W_DB_low_kJ": "lower W_DB of the conversion", "W_DB_high_kJ": "upper W_DB of the conversion",
        "W_DB_fit_struck_mass_kg": "struck mass of the W_DB(E_KB*) fit used",
        "W_DB_fit_n": "scenarios of that fit",
        "extrapolated": "whether the conversion left the fit's data",
        "conversion": "the conversion in words",
        "paper_section": "where the paper cites it",
        "quote": "the paper's sentence",
    },
    "side tests": {
        "test": "standard side test (fmvss214-mdb, iihs-side)",
        "quantity": "compared quantity (a summary column or a derived crush measure)",
        "unit": "its unit",
        "model": "the model's value",
        "model_face_half": "the model's value with the stand-in barrier face half as stiff",
        "model_face_double": "the model's value with the stand-in face twice as stiff",
        "face_sensitivity_pct": "largest change from the two stand-in faces [%]",
        "stand_in_sensitive": "the change exceeds sidecrash.sidetests.FACE_SENSITIVE_PCT",
        "published_low": "lower end of the published range",
        "published_high": "upper end of the published range",
        "published_mean": "published mean",
        "within_range": "1 when the model lies in the published range, 0 when not, NaN without one",
        "source": "reference key of the published figure",
        "note": "caveats",
    },
    "paper versus model": {
        "group": "group of the statement (Validation, Fig. 17, Table 6 ...)",
        "id": "statement or validation target id",
        "statement": "what the paper states",
        "source": "where it states it",
        "paper": "the paper's value or range",
        "model": "the study's value",
        STATUS_COLUMN: "pass, miss or not computed",
        "reason": "one-line reason of a miss",
        "docs": "the section of the docs that explains it",
    },
    "validation": {
        "target": "validation target of the calibration spec",
        "source": "where the expected value comes from",
        "expected": "expected value or range",
        "achieved": "the parameter set's value",
        "tolerance": "allowed deviation (or 'range')",
        "passed": "within the tolerance",
        "required": "whether the calibration must meet it",
        "description": "what the target is",
    },
    "calibration fit": {
        "parameter": "fitted parameter of the calibration spec",
        "initial": "starting value", "lower": "lower bound", "upper": "upper bound",
        "fitted": "fitted value", "fixed": "held at its initial value",
        "at_bound": "the fit stopped at a bound",
        "description": "what the parameter is",
    },
    "validation sensitivity": {
        "group": "parameter group changed (baseline: none)",
        "change_pct": "change of the group's stiffness [%]",
        E_SI_kJ: "E_SI of the example collision",
        "max_crush_B_m": "largest side crush of the example",
        "HIC36": "HIC36 of the example",
        "rib_deflection_mm": "rib deflection of the example",
        "d_<output>_pct": "change of that output from the baseline [%]",
    },
    "uncertainty design": {
        "row": "row of the design",
        "kind": "sensitivity (Saltelli design) or bands (Latin hypercube draws)",
        "sample": "row of the sensitivity sample (the draw of a bands row)",
        "replicate": "scrambled Sobol' replicate of a sensitivity row (-1 for bands rows)",
        "draw": "draw of the bands design (-1 for sensitivity rows)",
        "condition": "impact condition of a bands row (-1 for sensitivity rows)",
        "<input>": "the uncertain input's sampled value (a factor or a value, as its file says)",
        "condition.<key>": "the impact condition's scenario value",
        SCENARIO_COLUMN: "the scenario as canonical JSON",
    },
    "uncertainty runs": {
        STATUS_COLUMN: f"'{STATUS_OK}' or '{STATUS_FAILED}'",
        ERROR_COLUMN: "why a run failed",
        E_SI_kJ: "side impact energy", W_DB_kJ: "side deformation work", "HIC36": "head injury criterion",
        "rib_deflection_mm": "rib deflection", "P_<region>_AIS<n>": "risk, a fraction",
        "delta_v_B_kmh": "struck car's Delta-V",
    },
    "draw fits": {
        "draw": "parameter draw", "region": "body region", "ais_level": "AIS level",
        "a": "eq.-27 intercept of the draw's fit [-]", "b": "eq.-27 slope of the draw's fit [1/kJ]",
        "n": "scenarios of the draw fitted",
        "E_SI_min_kJ": "lowest E_SI of the draw's fitted scenarios (the nearest one below the fit interval where there is one)",
        "E_SI_max_kJ": "highest E_SI of the draw's fitted scenarios",
    },
    "risk bands": {
        "region": "body region", "ais_level": "AIS level", E_SI_kJ: "side impact energy",
        "n_draws": "parameter draws whose data cover this E_SI",
        "q05": "5 % quantile of the draws' fitted risks (fraction)", "q25": "25 % quantile",
        "q50": "median", "q75": "75 % quantile", "q95": "95 % quantile",
    },
    "sensitivity": {
        "output": "output column the indices are of", "input": "uncertain input",
        "N": "Saltelli base sample size of the indices (the first N (D + 2) collisions of the design)",
        "replicates": "scrambled Sobol' replicates the N base points are split into",
        "interval": "what the intervals are: replicate-t (the replicates' Student-t interval) or bootstrap (SALib's)",
        "S1_half_width": "half-width of the S1 interval", "ST_half_width": "half-width of the ST interval",
        "S1": "first-order Sobol index (with several replicates, their mean)", "S1_low": "lower end of its interval",
        "S1_high": "upper end of its interval", "ST": "total Sobol index (with several replicates, their mean)",
        "ST_low": "lower end of its interval", "ST_high": "upper end of its interval",
        "S1_bootstrap_half_width": "half-width of SALib's bootstrap interval of S1 over all N (D + 2) rows, as if independent draws",
        "ST_bootstrap_half_width": "half-width of SALib's bootstrap interval of ST over all N (D + 2) rows, as if independent draws",
        "pairing_correlation": "largest |rank correlation| over the replicates between the input's A and B columns at this N",
        "pairing_limit": "the limit above which that pairing biases the indices: 4 / sqrt(N / replicates)",
    },
    "sufficiency": {
        "region": "body region", "ais_level": "AIS level", "n": "scenarios fitted",
        "deviance_E_SI": "deviance of eq. 27 in E_SI alone",
        "deviance_E_SI_mass_ratio": "deviance with E_SI and the mass ratio m_A/m_B",
        "dispersion": "quasi-likelihood dispersion of the larger model",
        "F": "F statistic of the deviance change", "p_value": "its p value",
        "QAIC_E_SI": "quasi-AIC of the E_SI model", "QAIC_E_SI_mass_ratio": "quasi-AIC of the larger model",
        "c_mass_ratio": "coefficient of the mass ratio",
        "c_mass_ratio_low": "lower end of its interval", "c_mass_ratio_high": "upper end of its interval",
        "mass_ratio_min": "lowest mass ratio of the study", "mass_ratio_max": "highest mass ratio of the study",
        "E_SI_sufficient": "p >= 0.05: the mass ratio adds nothing significant",
    },
}

#: Every tabular output file (a path under results/<name>/, or where the command writes it):
#: pattern of its path -> (what it is, its column groups). ``<k>`` stands for a chunk number.
OUTPUT_FILES: dict[str, tuple[str, tuple[str, ...]]] = {
    "simulations.parquet": ("the study: one row per scenario of the grid", ("study inputs", "row identity", "run summary")),
    "chunks/chunk_<k>.parquet": ("one chunk of the study (gathered into simulations.parquet)",
                                 ("study inputs", "row identity", "run summary")),
    "timeseries/chunk=<k>/part-0.parquet": ("time histories of a chunk's scenarios, stacked", ("row identity", "time histories")),
    "example/timeseries.parquet": ("time histories of the example collision", ("time histories",)),
    "timeseries.parquet": ("`sidecrash simulate`: the run's time histories", ("time histories",)),
    "summary.json": ("`sidecrash simulate`: the run's summary (keys, not columns)", ("run summary", "run summary file")),
    "simulate_many": ("`sidecrash.simulate_many`: one row per scenario (a DataFrame)",
                      ("row identity", "batch inputs", "run summary")),
    "risk_coefficients.csv": ("the eq.-27 fits of the study (the paper's Table 4)", ("risk coefficients",)),
    "class_fits.csv": ("eq. 27 per vehicle class and with the class as a covariate beside the pooled curve "
                       "(sidecrash.analysis.classfit)", ("class fits",)),
    "risk_coefficients_plateau.csv": ("eq. 27 with a fitted upper plateau beside the paper's form "
                                      "(sidecrash.analysis.plateaufit)", ("plateau fits",)),
    "risk_coefficients_experiments.csv": ("the eq.-27 fits of the crash tests", ("risk coefficients",)),
    "delta_v_table.csv": ("the paper's Table 6: risks for a struck car's Delta-V", ("Table 6",)),
    "energy_balance_comparison.csv": ("the paper's Table 5: crash tests' energy balance beside the model", ("Table 5",)),
    "experiments.parquet": ("the crash tests' metrics", ("crash tests",)),
    "literature_reference_marks.csv": ("the cited literature risks placed on the E_SI axis (Figs. 18, 19)",
                                       ("reference marks",)),
    "side_test_comparison.csv": ("the standard side tests beside published figures", ("side tests",)),
    "paper_vs_model.csv": ("the paper's statements beside the study's values", ("paper versus model",)),
    "validation.csv": ("the parameter set's validation targets (also docs/validation.csv)", ("validation",)),
    "calibration/fit.csv": ("the calibration's fitted parameters (also docs/calibration-fit.csv)", ("calibration fit",)),
    "validation-sensitivity.csv": ("docs/validation-sensitivity.csv: the example's outputs with each group changed",
                                   ("validation sensitivity",)),
    "uncertainty/design.parquet": ("the uncertainty study's design", ("uncertainty design",)),
    "uncertainty/chunks/chunk_<k>.parquet": ("one chunk of the uncertainty runs", ("uncertainty design", "uncertainty runs")),
    "uncertainty/runs.parquet": ("the uncertainty runs: the design with its outputs", ("uncertainty design", "uncertainty runs")),
    "uncertainty/draw_fits.csv": ("eq. 27 fitted to each parameter draw", ("draw fits",)),
    "uncertainty/risk_bands.csv": ("quantiles of the draws' risk curves", ("risk bands",)),
    "uncertainty/sensitivity.csv": ("Sobol indices", ("sensitivity",)),
    "uncertainty/sufficiency.csv": ("is E_SI sufficient? eq. 27 against eq. 27 plus the mass ratio", ("sufficiency",)),
}


def _pattern_regex(pattern: str) -> re.Pattern[str]:
    text = re.escape(pattern)
    for name, (regex, _) in PLACEHOLDERS.items():
        text = text.replace(re.escape(name), regex)
    return re.compile(f"^{text}$")


def output_file(path: str) -> str | None:
    """The :data:`OUTPUT_FILES` key of a file's path (relative to its results folder, or a bare
    file name), None for a file the dictionary does not know."""
    path = path.replace("\\", "/")
    regexes = {key: re.escape(key).replace(re.escape("<k>"), r"\d+") for key in OUTPUT_FILES}
    for key, regex in regexes.items():  # the whole path first, then its longest known tail
        if re.fullmatch(regex, path):
            return key
    tails = [key for key, regex in regexes.items() if re.fullmatch(r".*/" + regex, path)]
    return max(tails, key=len) if tails else None


def describe_column(file_key: str, column: str) -> str | None:
    """The meaning of ``column`` in the output file ``file_key`` (:data:`OUTPUT_FILES`), or None
    when the dictionary does not document it there."""
    for group in OUTPUT_FILES[file_key][1]:
        for pattern, text in COLUMN_GROUPS[group].items():
            if _pattern_regex(pattern).match(column):
                return text
    return None


def columns_markdown() -> str:
    """docs/columns.md: every output file, its column groups, each column with its unit."""
    lines = ["# Output columns", "",
             "<!-- Generated from sidecrash.columns (COLUMN_GROUPS, OUTPUT_FILES) by tools/write_columns_doc.py;",
             "     tests/test_columns.py checks that this file is up to date. Do not edit by hand. -->", "",
             "Every table sidecrash writes, file by file, and every column of it. A column's unit is the",
             "suffix of its name (`_kJ`, `_kmh`, `_mm`, ...; `sidecrash.columns.unit_of`); risks are",
             "fractions 0..1 in every table (the figures draw them in %). Placeholders in a name:", ""]
    lines += [f"* `{name}`: {text}" for name, (_, text) in PLACEHOLDERS.items()]
    lines += ["", "## Files", "", "| file | what it is | column groups |", "|---|---|---|"]
    for key, (text, groups) in OUTPUT_FILES.items():
        links = ", ".join(f"[{g}](#{g.lower().replace(' ', '-')})" for g in groups)
        lines.append(f"| `{key}` | {text} | {links} |")
    for group, columns in COLUMN_GROUPS.items():
        files = ", ".join(f"`{k}`" for k, (_, groups) in OUTPUT_FILES.items() if group in groups)
        lines += ["", f"## {group}", "", f"In: {files}.", "", "| column | unit | meaning |", "|---|---|---|"]
        for pattern, text in columns.items():
            unit = unit_of(pattern.replace("<", "").replace(">", "")) or "-"
            lines.append(f"| `{pattern}` | {unit} | {text} |")
    return "\n".join(lines) + "\n"
