"""Shipped reference files load, carry provenance and resolvable citations, have consistent units and signs;
broken copies fail with one message naming file and field (headneck_cli.corridors)."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import pytest
import yaml

from headneck_cli.corridors import (
    QUANTITY_DIMENSION,
    SI_UNIT,
    X_DIMENSION,
    load_all,
    load_citations,
    load_corridor,
)
from headneck_cli.errors import HeadneckError
from headneck_cli.paths import CITATIONS_FILE, REFERENCE_DATA
from headneck_cli.units import to_si

EXPECTED = {
    "panjabi2001_main_motion",
    "nightingale2007_flexion_extension",
    "seed_model_results",
    "literature_quoted_by_seed",
    "strength_table6",
}
DEG = math.pi / 180


@pytest.fixture(scope="module")
def sets():
    return load_all(REFERENCE_DATA, CITATIONS_FILE)


@pytest.fixture(scope="module")
def citations():
    return load_citations(CITATIONS_FILE)


def _raw(name: str) -> dict:
    return yaml.safe_load((REFERENCE_DATA / f"{name}.yaml").read_text())


def test_every_shipped_file_loads(sets):
    assert EXPECTED <= set(sets)
    assert {p.stem for p in REFERENCE_DATA.glob("*.yaml")} == set(sets)


def test_every_point_has_provenance_and_a_resolvable_citation(sets, citations):
    for cs in sets.values():
        assert all(key in citations for key in cs.citations), cs.dataset
        for s in cs.series:
            for p in s.points:
                assert p.src in cs.sources, (cs.dataset, s.id)
                assert cs.sources[p.src].citation in citations, (cs.dataset, s.id)
                assert len(cs.sources[p.src].detail) > 10


def test_units_are_si_and_consistent_with_the_source(sets):
    for name, cs in sets.items():
        raw = {s["id"]: s for s in _raw(name)["series"]}
        for s in cs.series:
            r = raw[s.id]
            assert s.y_unit == SI_UNIT[QUANTITY_DIMENSION[s.quantity]] and s.x_unit == SI_UNIT[X_DIMENSION[s.x_label]]
            assert s.source_y_unit == r["y_unit"] and s.source_x_unit == r["x_unit"]
            fy = to_si(r["y_unit"], QUANTITY_DIMENSION[s.quantity])
            sign = r.get("sign_factor", 1)
            for p, rp in zip(s.points, r["points"]):
                if rp.get("mean") is not None:
                    assert p.mean == pytest.approx(sign * rp["mean"] * fy, rel=1e-12)
                if rp.get("sd") is not None:
                    assert p.sd == pytest.approx(rp["sd"] * fy, rel=1e-12)


def test_signs_map_to_seed_fig14(sets):
    pj = sets["panjabi2001_main_motion"]
    lb = pj.get("C0-C1_LB_curve").points[0]  # SAFER: +1.0045 Nm, +3.3146 deg = LEFT bending
    assert lb.label == "left" and lb.x < 0 and lb.mean == pytest.approx(-3.314625959 * DEG)
    ar = pj.get("C0-C1_AR_curve").points[0]  # SAFER + = left = our +AR
    assert ar.label == "left" and ar.x > 0 and ar.mean == pytest.approx(5.566149029 * DEG)
    fe = pj.get("C1-C2_FE_curve").points[0]
    assert fe.label == "flexion" and fe.mean == pytest.approx(12.19635628 * DEG)
    ng = sets["nightingale2007_flexion_extension"].get("C0-C2_extension")
    assert all(p.x < 0 and p.mean < 0 for p in ng.scored_points())  # the unscored 0 Nm start point is +0.255 deg
    # spot check of the sources README: O-C2 flexion at 1.5 Nm = 20.27 [15.25, 25.13] deg
    p = [p for p in sets["nightingale2007_flexion_extension"].get("C0-C2_flexion").points if p.x == 1.5][0]
    assert (p.mean / DEG, p.lower / DEG, p.upper / DEG) == pytest.approx((20.27, 15.25, 25.13), abs=0.01)


def test_gates_follow_the_rules(sets):
    hard = [(cs.dataset, s.id) for cs in sets.values() for s in cs.series if s.gate == "hard"]
    assert sorted(hard) == [
        ("nightingale2007_flexion_extension", "C0-C2_extension"),
        ("nightingale2007_flexion_extension", "C0-C2_flexion"),
    ]
    for cs in sets.values():
        for s in cs.series:
            if s.gate == "hard":
                assert s.role == "validation"
                assert all(not cs.sources[p.src].secondary and cs.sources[p.src].confidence != "low" for p in s.points)
            if cs.sources[s.src].secondary:
                assert s.gate == "soft"
    ng = sets["nightingale2007_flexion_extension"]
    for sid in ("C4-C5_flexion", "C4-C5_extension", "C6-C7_flexion", "C6-C7_extension"):
        assert (ng.get(sid).role, ng.get(sid).gate) == ("calibration", "soft")
    assert all(s.role == "seed_model" for s in sets["seed_model_results"].series)


# ------------------------------------------------------------------------------------------- broken copies


def _broken(tmp_path: Path, name: str, edit) -> Path:
    doc = copy.deepcopy(_raw(name))
    edit(doc)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def _fails(path: Path, citations, *fragments: str) -> str:
    with pytest.raises(HeadneckError) as exc:
        load_corridor(path, citations)
    msg = exc.value.message
    assert str(path) in msg and exc.value.file == str(path)
    for frag in fragments:
        assert frag in msg, msg
    return msg


def test_unknown_unit(tmp_path, citations):
    def edit(d):
        d["series"][0]["y_unit"] = "furlong"

    _fails(_broken(tmp_path, "nightingale2007_flexion_extension", edit), citations, "series[C0-C2_flexion].y_unit", "unknown unit")


def test_mismatched_units(tmp_path, citations):
    def edit(d):
        d["series"][0]["y_unit"] = "N/mm"  # a stiffness for a rotation

    _fails(_broken(tmp_path, "panjabi2001_main_motion", edit), citations, "series[C0-C1_FE_curve].y_unit", "angle")

    def edit_x(d):
        d["series"][0]["x_unit"] = "deg"  # an angle for a moment

    _fails(_broken(tmp_path, "panjabi2001_main_motion", edit_x), citations, "x_unit", "moment")


def test_missing_citation(tmp_path, citations):
    def edit(d):
        d["sources"]["nightingale_fig"]["citation"] = "nosuch2099"

    _fails(_broken(tmp_path, "nightingale2007_flexion_extension", edit), citations, "sources.nightingale_fig.citation", "nosuch2099")

    def edit_top(d):
        d["citations"].append("nosuch2099")

    _fails(_broken(tmp_path, "strength_table6", edit_top), citations, "citations[", "citations.yaml")


def test_missing_provenance(tmp_path, citations):
    def edit(d):
        d["series"][1]["src"] = "undefined_source"

    _fails(_broken(tmp_path, "seed_model_results", edit), citations, ".src", "undefined_source")

    def edit_point(d):
        d["series"][0]["points"][0]["src"] = "undefined_source"

    _fails(_broken(tmp_path, "seed_model_results", edit_point), citations, "points[0].src")

    def no_sources(d):
        del d["sources"]

    _fails(_broken(tmp_path, "seed_model_results", no_sources), citations, "sources", "Field required")


def test_missing_sign_convention(tmp_path, citations):
    def edit(d):
        del d["sign_convention"]

    _fails(_broken(tmp_path, "panjabi2001_main_motion", edit), citations, "sign_convention")


def test_point_fields_must_match_the_kind(tmp_path, citations):
    def edit(d):
        del d["series"][1]["points"][1]["sd"]  # Jordan men, flexion

    _fails(_broken(tmp_path, "strength_table6", edit), citations, "series[jordan_men].points[1].sd", "needs sd")

    def inverted(d):
        p = d["series"][0]["points"][1]
        p["lower"], p["upper"] = p["upper"], p["lower"]

    _fails(_broken(tmp_path, "nightingale2007_flexion_extension", inverted), citations, "points[1].mean", "lower < mean < upper")

    def bad_value(d):
        d["series"][0]["points"][1]["mean"] = "twelve"

    _fails(_broken(tmp_path, "nightingale2007_flexion_extension", bad_value), citations, "series[0:C0-C2_flexion].points[1].mean")


def test_hard_gate_refused_on_secondary_or_calibration_or_seed_model(tmp_path, citations):
    def secondary_hard(d):
        d["gate"] = "hard"  # Panjabi ROM is secondary (JOSR 2024)

    _fails(_broken(tmp_path, "panjabi2001_main_motion", secondary_hard), citations, ".gate", "secondary")

    def calibration_hard(d):
        d["series"][2]["gate"] = "hard"  # C4-C5 flexion, calibration

    _fails(_broken(tmp_path, "nightingale2007_flexion_extension", calibration_hard), citations, "series[C4-C5_flexion].gate", "calibration")

    def seed_hard(d):
        d["gate"] = "hard"

    _fails(_broken(tmp_path, "seed_model_results", seed_hard), citations, ".gate", "seed_model")


def test_dataset_must_match_file_and_yaml_must_parse(tmp_path, citations):
    def edit(d):
        d["dataset"] = "something_else"

    _fails(_broken(tmp_path, "strength_table6", edit), citations, "dataset", "file name")
    bad = tmp_path / "bad.yaml"
    bad.write_text("dataset: [unclosed\n")
    _fails(bad, citations, "not valid YAML")
