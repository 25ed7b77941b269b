"""Reconstruction tools: risks at an energy, energy from a risk or from observed outcomes.

The coefficient table here is SYNTHETIC (made-up a, b, errors), not a study result."""
from __future__ import annotations

import math

import pandas as pd
import pytest
from scipy.optimize import brentq
from scipy.special import expit, logit
from scipy.stats import norm

from sidecrash.cli import main
from sidecrash.errors import InputError
from sidecrash.analysis.reconstruct import energy_from_outcomes, energy_from_risk, risk_at_energy

Z95 = norm.ppf(0.975)


def synthetic_table():
    rows = [
        dict(region="torso", ais_level=3, a=-3.0, b=0.03, se_a=0.2, se_b=0.002, cov_ab=-3.0e-4),
        dict(region="torso", ais_level=4, a=-4.3, b=0.03, se_a=0.25, se_b=0.0022, cov_ab=-4.0e-4),
        dict(region="head", ais_level=3, a=-6.0, b=0.02, se_a=0.3, se_b=0.002, cov_ab=-5.0e-4),
    ]
    frame = pd.DataFrame(rows)
    frame["E_SI_min_kJ"], frame["E_SI_max_kJ"] = 30.0, 350.0
    return frame


def test_risk_at_energy_with_delta_method_band():
    table = synthetic_table()
    out = risk_at_energy(table, [75.0, 200.0])
    row = out[(out.region == "torso") & (out.ais_level == 3) & (out.E_SI_kJ == 75.0)].iloc[0]
    eta = -3.0 + 0.03 * 75.0
    sd = math.sqrt(0.2**2 + 75.0**2 * 0.002**2 + 2 * 75.0 * -3.0e-4)
    assert row.risk == pytest.approx(expit(eta), rel=1e-12)
    assert row.ci_low == pytest.approx(expit(eta - Z95 * sd), rel=1e-10)
    assert row.ci_high == pytest.approx(expit(eta + Z95 * sd), rel=1e-10)
    assert len(out) == 6


def test_energy_from_risk_inverts_the_curve_and_fieller_interval():
    table = synthetic_table()
    res = energy_from_risk(table, "torso", 3, [0.33, 0.6]).iloc[0]
    assert res.E_SI_kJ == pytest.approx((logit(0.33) + 3.0) / 0.03, rel=1e-12)
    # Each interval end solves (a + b E - logit P)^2 = z^2 var(eta(E)).
    for e in (res.E_SI_low_kJ, res.E_SI_high_kJ):
        var = 0.2**2 + e * e * 0.002**2 + 2 * e * -3.0e-4
        assert (-3.0 + 0.03 * e - logit(0.33)) ** 2 == pytest.approx(Z95**2 * var, rel=1e-9)
    assert res.E_SI_low_kJ < res.E_SI_kJ < res.E_SI_high_kJ


def test_out_of_range_is_a_clear_error():
    table = synthetic_table()
    with pytest.raises(InputError) as exc:
        energy_from_risk(table, "head", 3, 0.9)          # head AIS3 reaches only expit(1) = 0.73
    assert "fitted range" in str(exc.value)
    with pytest.raises(InputError):
        risk_at_energy(table, 500.0)
    with pytest.raises(InputError) as exc:
        energy_from_risk(table, "torso", 5, 0.3)
    assert "torso AIS3" in str(exc.value)


def test_energy_from_outcomes_maximum_likelihood():
    table = synthetic_table()
    res = energy_from_outcomes(table, {("torso", 3): True, ("torso", 4): False})
    # d/dE [log p3 + log(1 - p4)] = b (1 - p3) - b p4 = 0  ->  p3 + p4 = 1.
    e_ref = brentq(lambda e: expit(-3.0 + 0.03 * e) + expit(-4.3 + 0.03 * e) - 1.0, 30.0, 350.0)
    assert res["E_SI_kJ"] == pytest.approx(e_ref, abs=1e-4)

    def loglik(e):
        return math.log(expit(-3.0 + 0.03 * e)) + math.log(1 - expit(-4.3 + 0.03 * e))

    drop = 0.5 * 3.841458820694124  # chi-square(1) 95 % / 2
    # An interval end solves loglik = max - drop; NaN means the likelihood stays above that cut
    # up to the end of the fitted range (the outcomes do not bound the energy on that side).
    for e, end in ((res["E_SI_low_kJ"], 30.0), (res["E_SI_high_kJ"], 350.0)):
        if math.isnan(e):
            assert loglik(end) > loglik(e_ref) - drop
        else:
            assert loglik(e) == pytest.approx(loglik(e_ref) - drop, abs=1e-5)
    assert math.isfinite(res["E_SI_low_kJ"]) or math.isfinite(res["E_SI_high_kJ"])
    assert res["at_range_end"] == 0.0


def test_cli_risk_and_energy(tmp_path, capsys):
    path = tmp_path / "synthetic_coefficients.csv"
    table = synthetic_table()
    for col in ("a_ci_low", "a_ci_high", "b_ci_low", "b_ci_high"):
        table[col] = 0.0
    table["n"], table["deviance"] = 10, 0.0
    table["E_SI_data_min_kJ"], table["E_SI_data_max_kJ"] = 30.0, 350.0
    table.to_csv(path, index=False)
    assert main(["risk", "--esi", "75", "--coefficients", str(path)]) == 0
    assert f"{expit(-3.0 + 0.03 * 75):.4g}" in capsys.readouterr().out
    assert main(["energy", "--from-risk", "torso", "3", "0.33", "--coefficients", str(path)]) == 0
    assert f"{(logit(0.33) + 3.0) / 0.03:.4g}" in capsys.readouterr().out
    assert main(["energy", "--outcome", "torso:AIS3=yes", "--outcome", "torso:AIS4=no", "--coefficients", str(path)]) == 0
    capsys.readouterr()
    for argv in (["energy", "--outcome", "torso3", "--coefficients", str(path)],
                 ["risk", "--esi", "75", "--coefficients", str(tmp_path / "none.csv")],
                 ["energy", "--from-risk", "head", "3", "0.99", "--coefficients", str(path)]):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_range_is_the_data_span_when_known():
    # The curve beyond the energies its scenarios span is an extrapolation: refused.
    table = synthetic_table()
    table["E_SI_data_min_kJ"], table["E_SI_data_max_kJ"] = 20.0, 155.0
    assert len(risk_at_energy(table, 150.0)) == 3
    with pytest.raises(InputError) as exc:
        risk_at_energy(table, 200.0)
    assert "30-155 kJ" in str(exc.value)


def test_extrapolation_only_when_asked(tmp_path, capsys):
    table = synthetic_table()
    table["E_SI_data_min_kJ"], table["E_SI_data_max_kJ"] = 20.0, 155.0
    risks = risk_at_energy(table, [100.0, 500.0], extrapolate=True)
    assert risks.loc[risks["E_SI_kJ"] == 100.0, "extrapolated"].eq(False).all()
    assert risks.loc[risks["E_SI_kJ"] == 500.0, "extrapolated"].all()
    path = tmp_path / "coefficients.csv"
    for col in ("a_ci_low", "a_ci_high", "b_ci_low", "b_ci_high"):
        table[col] = 0.0
    table["n"], table["deviance"] = 10, 0.0
    table.to_csv(path, index=False)
    assert main(["risk", "--esi", "500", "--coefficients", str(path)]) == 2
    err = capsys.readouterr().err
    assert "--extrapolate" in err and len(err.strip().splitlines()) == 1
    assert main(["risk", "--esi", "500", "--extrapolate", "--coefficients", str(path)]) == 0
    out = capsys.readouterr().out
    assert "extrapolated" in out and "True" in out
