"""sidecrash.plotting.uncertainty: the risk bands, the Sobol indices and the sufficiency figure."""
from __future__ import annotations

import numpy as np
import pandas as pd

from sidecrash.plotting import uncertainty

PNG = b"\x89PNG\r\n\x1a\n"


def _bands() -> pd.DataFrame:
    # SYNTHETIC bands (not model output): quantiles of logit curves around a = -3, b = 0.03 [1/kJ].
    e = np.linspace(30.0, 150.0, 13)
    rows = []
    for region, level in (("head", 3), ("torso", 3)):
        for q, db in (("q05", -0.006), ("q25", -0.003), ("q50", 0.0), ("q75", 0.003), ("q95", 0.006)):
            rows.append(pd.DataFrame({"region": region, "ais_level": level, "E_SI_kJ": e, "q": q,
                                      "risk": 1 / (1 + np.exp(3.0 - (0.03 + db) * e))}))
    long = pd.concat(rows)
    return long.pivot_table(index=["region", "ais_level", "E_SI_kJ"], columns="q", values="risk").reset_index()


def _coefficients() -> pd.DataFrame:
    # SYNTHETIC eq.-27 coefficients (not model output).
    return pd.DataFrame({"region": ["head", "torso"], "ais_level": [3, 3], "a": [-3.0, -3.0], "b": [0.03, 0.03],
                         "E_SI_data_min_kJ": [40.0, 40.0], "E_SI_data_max_kJ": [140.0, 140.0]})


def _sensitivity() -> pd.DataFrame:
    # SYNTHETIC Sobol table (not model output).
    rows = []
    for output in ("E_SI_kJ", "P_torso_AIS3"):
        for name, s1 in (("k3_scale", 0.6), ("friction", 0.1)):
            rows.append({"output": output, "input": name, "S1": s1, "S1_low": s1 - 0.05, "S1_high": s1 + 0.05,
                         "ST": s1 + 0.1, "ST_low": s1 + 0.05, "ST_high": s1 + 0.15})
    return pd.DataFrame(rows)


def _study() -> pd.DataFrame:
    # SYNTHETIC study table (not model output).
    e = np.linspace(30.0, 150.0, 30)
    return pd.DataFrame({"status": "ok", "E_SI_kJ": e, "P_torso_AIS3": 1 / (1 + np.exp(3.0 - 0.03 * e)),
                         "striking_mass_kg": 1500.0, "struck_mass_kg": np.resize([1000.0, 2000.0, 3000.0], e.size)})


def test_the_three_figures_are_pngs(tmp_path):
    assert uncertainty.plot_risk_bands(_bands(), _coefficients(), tmp_path / "b.png", dpi=40).read_bytes()[:8] == PNG
    assert uncertainty.plot_sensitivity(_sensitivity(), tmp_path / "s.png", dpi=40).read_bytes()[:8] == PNG
    tests = pd.DataFrame({"region": ["torso"], "ais_level": [3], "E_SI_sufficient": [True], "F": [0.5], "p_value": [0.6]})
    assert uncertainty.plot_sufficiency(_study(), tests, tmp_path / "f.png", dpi=40).read_bytes()[:8] == PNG


def test_titles_are_names_and_risk_is_in_percent():
    fig = uncertainty.plot_sensitivity(_sensitivity(), None)
    titles = [ax.get_title() for ax in fig.axes]
    assert titles == ["side impact energy $E_{SI}$\n[kJ]", "torso AIS3+ risk\n[%]"]
    ticks = [t.get_text() for t in fig.axes[0].get_yticklabels()]
    assert ticks == ["k3 scale", "friction"]
    uncertainty.plt.close(fig)
    fig = uncertainty.plot_risk_bands(_bands(), _coefficients(), None)
    ax = fig.axes[0]
    assert ax.get_xlabel() == "side impact energy $E_{SI}$ [kJ]" and ax.get_ylabel() == "injury risk [%]"
    median = [line for line in ax.get_lines() if line.get_label() == "median of the draws"][0]
    e = np.asarray(median.get_xdata(), float)
    np.testing.assert_allclose(median.get_ydata(), 100 / (1 + np.exp(3.0 - 0.03 * e)), rtol=1e-9)
    uncertainty.plt.close(fig)
    tests = pd.DataFrame({"region": ["torso"], "ais_level": [3], "E_SI_sufficient": [True], "F": [0.5], "p_value": [0.6]})
    fig = uncertainty.plot_sufficiency(_study(), tests, None)
    texts = [fig.axes[0].get_title(), fig.axes[0].get_xlabel(), fig.axes[0].get_ylabel(), fig.axes[1].get_ylabel()]
    assert not any(raw in text for text in texts for raw in ("E_SI_kJ", "P_torso_AIS3", "m_A / m_B"))
    assert texts[2] == "torso AIS3+ risk [%]" and texts[3] == "mass ratio $m_A/m_B$ [-]"
    uncertainty.plt.close(fig)


def test_sensitivity_figure_shows_every_sample_size():
    """A table with the indices at several N (column N): one total-index bar series per N and the
    first-order series at the largest, each in the legend. SYNTHETIC table."""
    table = pd.concat([_sensitivity().assign(N=n) for n in (128, 256, 512)], ignore_index=True)
    fig = uncertainty.plot_sensitivity(table, None)
    labels = [t.get_text() for t in fig.axes[len(fig.axes) - 1].get_legend().get_texts()]
    assert labels == ["total ST, N = 128", "total ST, N = 256", "total ST, N = 512", "first order S1, N = 512"]
    assert len(fig.axes) == 2
    uncertainty.plt.close(fig)


def test_the_sensitivity_title_names_the_kind_of_interval():
    """A table of replicated designs is drawn with the replicates' Student-t intervals named
    (and their number), a single design's with the bootstrap's."""
    one = uncertainty.plot_sensitivity(_sensitivity().assign(replicates=1, interval="bootstrap"), None)
    assert "bootstrap intervals" in one._suptitle.get_text() and "replicates" not in one._suptitle.get_text()
    many = uncertainty.plot_sensitivity(_sensitivity().assign(replicates=8, interval="replicate-t"), None)
    text = many._suptitle.get_text()
    assert "8 replicates" in text and "Student-t intervals" in text and "bootstrap" not in text
    uncertainty.plt.close(one)
    uncertainty.plt.close(many)
