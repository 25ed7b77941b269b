"""sidecrash.literature: the cited reference points of the risk figures (loading, checks,
placement on E_SI). Moved from tests/test_experiments_study.py (one test module per module)."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from sidecrash import literature
from sidecrash.analysis import delta_v
from sidecrash.errors import InputError
from test_experiments_study import synthetic_simulations

ROOT = Path(__file__).resolve().parents[1]
PAPER = Path(os.environ.get("SIDECRASH_PAPER", ROOT.parent / "shared" / "paper"))


# --------------------------------------------------------------------------------------------
# Literature reference marks
# --------------------------------------------------------------------------------------------


def _normalised(text: str) -> str:
    return " ".join(text.replace("\u2013", "-").split())


def test_literature_points_are_loaded_by_name_with_their_provenance():
    refs = literature.load_reference_points("literature_reference_points")
    assert Path(refs.source).name == "literature_reference_points.yaml"
    assert sorted(p.reference for p in refs.points) == [22, 28]
    for point in refs.points:
        assert literature.NOT_A_MEASUREMENT in point.label and f"[{point.reference}]" in point.label
        assert point.quote and point.paper_section.startswith("4 Discussion") and point.what
    (ref28,) = refs.by_reference(28)
    assert ref28.mark == "point" and ref28.conversion == {
        "method": "kinetic_energy", "mass_kg": 1500.0, "speed_kmh": 36.0, "paper_E_SI_kJ": 75.0,
        "note": ref28.conversion["note"]}
    assert [(r.quantity, r.ais_level, r.risk_low) for r in ref28.risks] == [("torso", 3, 0.91), ("torso", 4, 0.80)]
    (ref22,) = refs.by_reference(22)
    assert ref22.mark == "interval" and ref22.conversion["delta_v_kmh"] == (32.0, 40.0)
    assert [(r.quantity, r.ais_level, r.risk_low, r.risk_high, r.panels) for r in ref22.risks] == \
        [("joint", 4, 0.05, 0.13, ("torso", "head"))]
    papers = sorted(PAPER.glob("*.txt"))
    if not papers:
        pytest.skip(f"paper text not found at {PAPER} (set SIDECRASH_PAPER)")
    text = _normalised(papers[0].read_text(encoding="utf-8"))
    for point in refs.points:  # every quote is the paper's text (spacing and dashes normalised)
        assert _normalised(point.quote) in text, point.id


def test_ref_28_mark_is_the_papers_75_kJ_conversion():
    marks = literature.place_reference_points("literature_reference_points", synthetic_simulations())
    ref28 = marks.loc[marks["reference"] == 28].set_index("ais_level")
    assert (ref28[["E_SI_low_kJ", "E_SI_high_kJ"]] == 0.5 * 1500.0 * (36.0 / 3.6) ** 2 / 1000.0).all().all()
    assert ref28["E_SI_low_kJ"].iloc[0] == 75.0
    assert ref28.loc[3, "risk_low"] == 0.91 and ref28.loc[4, "risk_high"] == 0.80
    assert (ref28["panel_region"] == "torso").all() and (ref28["mark"] == "point").all()
    assert ref28["quote"].str.contains("36 km/h").all()
    # the point needs no study at all
    alone = literature.ReferenceSet("x", "x", "x", literature.load_reference_points().by_reference(28))
    assert len(literature.place_reference_points(alone)) == 2


def test_ref_22_placement_matches_an_independent_computation_from_the_wdb_fit(tmp_path):
    rng = np.random.default_rng(11)
    e_kb = np.linspace(15.0, 110.0, 16)
    w_db = 1.3 * e_kb + 0.0035 * e_kb ** 2 + rng.normal(0.0, 1.5, e_kb.size)
    sims = pd.DataFrame({"status": "ok", "struck_mass_kg": 1500.0, "E_KB0_kJ": 0.0, "E_KB_END_kJ": e_kb, "W_DB_kJ": w_db})
    sims["E_SI_kJ"] = sims["E_KB_END_kJ"] + sims["W_DB_kJ"]
    sims = pd.concat([sims, sims.assign(struck_mass_kg=1000.0, W_DB_kJ=4.0 * e_kb)], ignore_index=True)  # ignored
    sims.to_parquet(tmp_path / "sims.parquet")
    literature.write_reference_marks("literature_reference_points", tmp_path / "sims.parquet", 2, tmp_path / "marks.csv")
    marks = literature.read_reference_marks(tmp_path / "marks.csv")
    ref22 = marks.loc[marks["reference"] == 22]
    assert sorted(ref22["panel_region"]) == ["head", "torso"] and (ref22["quantity"] == "joint").all()
    # independent: least squares W_DB = c1 E + c2 E^2 through the origin over the 1500 kg class
    c, *_ = np.linalg.lstsq(np.column_stack([e_kb, e_kb ** 2]), w_db, rcond=None)
    dv = np.array([32.0, 40.0]) * 1000.0 / 3600.0
    kb = 0.5 * 1500.0 * dv ** 2 / 1000.0
    e_si = kb + c[0] * kb + c[1] * kb ** 2
    np.testing.assert_allclose(ref22["E_SI_low_kJ"], e_si[0], rtol=1e-9)
    np.testing.assert_allclose(ref22["E_SI_high_kJ"], e_si[1], rtol=1e-9)
    np.testing.assert_allclose(ref22["E_KB_star_low_kJ"], 59.259259259, rtol=1e-9)
    assert (ref22["risk_low"] == 0.05).all() and (ref22["risk_high"] == 0.13).all()
    assert (ref22["W_DB_fit_struck_mass_kg"] == 1500.0).all() and (ref22["W_DB_fit_n"] == 16).all()
    assert not ref22["extrapolated"].any()
    # the same numbers as the study's Table 6 (delta_v.delta_v_table)
    coefficients = pd.DataFrame({"region": ["head", "torso"], "ais_level": [4, 4], "a": [-10.0, -2.5], "b": [0.04, 0.02],
                                 "E_SI_min_kJ": 30.0, "E_SI_max_kJ": 350.0})
    table6 = delta_v.delta_v_table(sims, coefficients, delta_v.DEFAULT_DELTA_V)
    np.testing.assert_allclose(table6["E_SI_kJ"], e_si, rtol=1e-9)
    with pytest.raises(InputError, match="delta_v_wdb"):
        literature.place_reference_points("literature_reference_points")  # ref. [22] needs the study


def _reference_file(tmp_path, change):
    data = yaml.safe_load((ROOT / "sidecrash" / "data" / "literature_reference_points.yaml").read_text(encoding="utf-8"))
    change(data["points"])
    path = tmp_path / "refs.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    return path


@pytest.mark.parametrize("change, field", [
    (lambda p: p[0].update(label="ref. [28], barrier impact"), "points[0].label"),
    (lambda p: p[0].update(label="barrier impact (not a measurement)"), "points[0].label"),
    (lambda p: p[0]["conversion"].update(paper_E_SI_kJ=90.0), "points[0].conversion.paper_E_SI_kJ"),
    (lambda p: p[0]["risks"][0].update(risk=91.0), "points[0].risks[0].risk"),
    (lambda p: p[0]["risks"][0].update(panels=["head"]), "points[0].risks[0].panels"),
    (lambda p: p[1]["risks"][0].update(ais_level=5), "points[1].risks[0].ais_level"),
    (lambda p: p[1]["conversion"].update(method="guess"), "points[1].conversion.method"),
    (lambda p: p[1].pop("quote"), "points[1].quote"),
])
def test_bad_reference_file_names_the_entry(tmp_path, change, field):
    path = _reference_file(tmp_path, change)
    with pytest.raises(InputError) as info:
        literature.load_reference_points(path)
    assert info.value.field == f"{path}: {field}"
    with pytest.raises(InputError) as info:
        literature.check_config(str(path))
    assert info.value.field == f"plots.reference_points: {path}: {field}"


def test_reference_points_config():
    assert literature.check_config(None) is None
    assert len(literature.check_config("literature_reference_points").points) == 2
    with pytest.raises(InputError) as info:
        literature.check_config("no_such_set")
    assert info.value.field == "plots.reference_points"


@pytest.mark.parametrize("change, field, needle", [
    (lambda p: p[1]["risks"][0].update(risk_low=0.2, risk_high=0.1), "points[1].risks[0].risk_high", "risk_low"),
    (lambda p: p[1]["risks"][0].update(risk=0.1), "points[1].risks[0]", "not both"),
    (lambda p: p[1].update(mark="point"), "points[1].mark", "interval"),
    (lambda p: p[1]["conversion"].update(paper_E_SI_kJ=80.0), "points[1].conversion.paper_E_SI_kJ", "one of the keys"),
    (lambda p: p[1]["conversion"].update(delta_v_kmh=[30.0, 35.0, 40.0]), "points[1].conversion.delta_v_kmh",
     "one or two"),
    (lambda p: p[1].update(id=p[0]["id"]), "points", "unique ids"),
    (lambda p: p[0].update(reference=0), "points[0].reference", "reference list"),
    (lambda p: p[0].update(what="  "), "points[0].what", "non-empty text"),
])
def test_cross_field_rules_of_a_reference_file(tmp_path, change, field, needle):
    path = _reference_file(tmp_path, change)
    with pytest.raises(InputError) as info:
        literature.load_reference_points(path)
    assert info.value.field == f"{path}: {field}"
    assert needle in info.value.allowed


def test_unknown_reference_set_or_missing_file():
    with pytest.raises(InputError) as info:
        literature.load_reference_points("no_such_set")
    assert info.value.field == "reference points" and "literature_reference_points" in info.value.allowed
    with pytest.raises(InputError) as info:
        literature.load_reference_points("/nonexistent/refs.yaml")
    assert "an existing YAML file" in info.value.allowed


def test_joint_risk_names_its_panels_in_the_schema(tmp_path):
    def drop_panels(points):
        del points[1]["risks"][0]["panels"]

    path = _reference_file(tmp_path, drop_panels)
    with pytest.raises(InputError) as info:
        literature.load_reference_points(path)
    assert info.value.field == f"{path}: points[1].risks[0].panels"
    assert "required" in info.value.allowed
