"""Scoring kernel on hand-computed cases (headneck_cli.scoring)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from headneck_cli.corridors import load_corridor
from headneck_cli.results import Comparison, ComparedPoint
from headneck_cli.scoring import (
    compare_curve,
    compare_values,
    corridor_point_scores,
    corridor_rating,
    corridor_z,
    evaluate_point,
    fraction_inside,
    inside_range,
    iso_default_widths,
    point_kind,
    relative_error,
    score_comparisons,
    within_k,
    z_score,
)

# ------------------------------------------------------------------------------------------- kernel


def test_z_score_arithmetic():
    assert z_score(12.0, 10.0, 2.0) == pytest.approx(1.0)
    assert z_score(7.0, 10.0, 2.0) == pytest.approx(-1.5)
    np.testing.assert_allclose(z_score([10, 11, 13], [10, 10, 10], [1, 2, 3]), [0.0, 0.5, 1.0])
    with pytest.raises(ValueError):
        z_score(1.0, 1.0, 0.0)


def test_within_k_edges():
    assert within_k(1.0, 1.0) and within_k(-1.0, 1.0)
    assert not within_k(1.0 + 1e-9, 1.0)
    assert within_k(1.9, 2.0) and not within_k(-2.1, 2.0)
    assert not within_k(math.nan, 1.0)


def test_range_inside_at_the_edges():
    lo, up = 2.0, 5.0
    assert inside_range(2.0, lo, up) and inside_range(5.0, lo, up) and inside_range(3.3, lo, up)
    assert not inside_range(2.0 - 1e-12, lo, up) and not inside_range(5.0 + 1e-12, lo, up)
    assert not inside_range(math.nan, lo, up)


def test_relative_error():
    assert relative_error(11.0, 10.0) == pytest.approx(0.1)
    assert relative_error(9.0, 10.0) == pytest.approx(-0.1)
    assert relative_error(-11.0, -10.0) == pytest.approx(-0.1)  # relative to |mean|: more negative -> negative
    with pytest.raises(ValueError):
        relative_error(1.0, 0.0)


def test_fraction_inside():
    assert fraction_inside([1, 2, 3, 4], 0.0, 2.5) == pytest.approx(0.5)
    assert fraction_inside([1, math.nan], 0.0, 2.0) == pytest.approx(0.5)  # no model value = outside
    assert fraction_inside([1.0, 2.0], [0.0, 2.0], [1.0, 3.0]) == pytest.approx(1.0)  # edges inside


def test_corridor_z_is_one_sided():
    # mean 10, lower 8 (SD below = 2), upper 14 (SD above = 4)
    np.testing.assert_allclose(corridor_z([14, 8, 17, 6, 10], 10, 8, 14), [1.0, -1.0, 1.75, -2.0, 0.0])
    with pytest.raises(ValueError):
        corridor_z(1.0, 1.0, 1.0, 2.0)


def test_corridor_rating_mean_curve_scores_one():
    mean = np.array([1.0, 2.0, 3.0])
    assert np.all(corridor_point_scores(mean, mean, mean - 0.5, mean + 1.0) == 1.0)


def test_corridor_rating_far_outside_scores_zero():
    mean = np.array([1.0, 2.0, 3.0])
    far = mean + 10.0
    assert np.all(corridor_point_scores(far, mean, mean - 0.5, mean + 1.0) == 0.0)
    assert np.all(corridor_point_scores(mean - 10.0, mean, mean - 0.5, mean + 1.0) == 0.0)
    assert corridor_point_scores([math.nan], [1.0], [0.0], [2.0])[0] == 0.0


def test_corridor_rating_monotone_between():
    t = np.linspace(0.0, 3.0, 301)  # model = mean + t SD
    r = corridor_point_scores(10.0 + 2.0 * t, 10.0, 8.0, 12.0)
    assert np.all(np.diff(r) <= 0.0)
    assert np.all(r[t <= 1.0] == 1.0) and np.all(r[t >= 2.0] == 0.0)
    # exponent 2 between inner (1 SD) and outer (2 SD): at 1.5 SD ((2 - 1.5) / (2 - 1))**2 = 0.25
    assert corridor_point_scores(13.0, 10.0, 8.0, 12.0) == pytest.approx(0.25)
    assert corridor_rating(1.5, 1.0, 2.0) == pytest.approx(0.25)
    assert corridor_rating(-1.5, 1.0, 2.0, exponent=1.0) == pytest.approx(0.5)
    with pytest.raises(ValueError):
        corridor_rating(0.0, 2.0, 2.0)


def test_iso_default_widths():
    inner, outer = iso_default_widths([0.0, -4.0, 2.0])
    assert inner == pytest.approx(0.2) and outer == pytest.approx(2.0)


# ------------------------------------------------------------------------------------------- points and scores


def _cmp(points, gate="hard", role="validation", dataset="d"):
    return Comparison(
        dataset=dataset, role=role, gate=gate, quantity="rotation", level="C3-C4", mode="flexion",
        x_label="moment", x_unit="N m", y_unit="rad", points=points,
    )


def test_point_kind_from_fields():
    assert point_kind(ComparedPoint(x=0, model=1, ref_mean=1, ref_sd=1)) == "mean_sd"
    assert point_kind(ComparedPoint(x=0, model=1, ref_mean=1, ref_lower=0, ref_upper=2)) == "corridor"
    assert point_kind(ComparedPoint(x=0, model=1, ref_lower=0, ref_upper=2)) == "range"
    assert point_kind(ComparedPoint(x=0, model=1, ref_mean=1)) == "mean_only"
    with pytest.raises(ValueError):
        point_kind(ComparedPoint(x=0, model=1))


def test_sd_points_use_k_by_gate():
    pts = [ComparedPoint(x=0, model=m, ref_mean=10.0, ref_sd=2.0) for m in (10.0, 12.0, 13.0, 15.0)]
    hard = score_comparisons([_cmp(pts, gate="hard")])[0]
    soft = score_comparisons([_cmp(pts, gate="soft")])[0]
    assert (hard.points, hard.within, hard.score) == (4, 2, 0.5)  # |z| = 0, 1 within k = 1
    assert (soft.points, soft.within, soft.score) == (4, 3, 0.75)  # |z| = 0, 1, 1.5 within k = 2
    assert "|z| <= 1" in hard.method and "|z| <= 2" in soft.method
    custom = score_comparisons([_cmp(pts, gate="hard")], k_hard=2.5)[0]
    assert custom.within == 4
    z = evaluate_point(pts[2], "hard").z
    assert z == pytest.approx(1.5)


def test_range_points():
    pts = [ComparedPoint(x=0, model=m, ref_lower=1.0, ref_upper=2.0) for m in (1.0, 2.0, 2.5, None)]
    s = score_comparisons([_cmp(pts)])[0]
    assert (s.points, s.within, s.score) == (4, 2, 0.5)
    assert "without a model value" in s.method


def test_corridor_points_fraction_and_score():
    # corridor mean 10, lines 8 / 12 (SD 2): model at 0, 1, 1.5, 3 SD -> ratings 1, 1, 0.25, 0
    pts = [ComparedPoint(x=i, model=m, ref_mean=10.0, ref_lower=8.0, ref_upper=12.0) for i, m in enumerate((10, 12, 13, 16))]
    s = score_comparisons([_cmp(pts, gate="hard")])[0]
    assert (s.points, s.within) == (4, 2)
    assert s.score == pytest.approx((1 + 1 + 0.25 + 0) / 4)
    assert "ISO/TS 18571" in s.method


def test_mean_only_reported_and_grouping():
    rep = [ComparedPoint(x=0, model=m, ref_mean=10.0) for m in (11.0, 7.0, None)]
    sd = [ComparedPoint(x=0, model=10.0, ref_mean=10.0, ref_sd=1.0)]
    scores = score_comparisons([_cmp(rep, gate="soft"), _cmp(sd, gate="soft"), _cmp(sd, dataset="e", gate="soft")])
    assert [(s.dataset, s.points) for s in scores] == [("d", 2), ("d", 1), ("e", 1)]
    r = scores[0]
    assert r.within == 0 and r.score == pytest.approx(1 - (0.1 + 0.3) / 2)
    assert r.method.startswith("reported only")
    # relative error beyond 100 % clips the score at 0
    assert score_comparisons([_cmp([ComparedPoint(x=0, model=35.0, ref_mean=10.0)])])[0].score == 0.0


# ------------------------------------------------------------------------------------------- compare helpers


@pytest.fixture()
def hand_set(tmp_path):
    """A small reference file (deg, Nm) with a corridor, an SD series and a mean-only series with a tolerance."""
    (tmp_path / "citations.yaml").write_text(yaml.safe_dump({"hand": {"reference": "hand-made test data"}}))
    doc = {
        "dataset": "hand", "title": "hand cases", "citations": ["hand"],
        "specimens": {"n": 1, "type": "none (test)"},
        "setup": {"fixation": "none", "load_type": "none", "load_levels": "none"},
        "sign_convention": "source + = left lateral bending, ours + = right: factor -1",
        "how_obtained": "typed for the test", "confidence": "high", "role": "validation", "gate": "hard",
        "gate_rationale": "test data for the scoring kernel",
        "sources": {"h": {"citation": "hand", "method": "assumed", "detail": "hand-made", "confidence": "high"}},
        "series": [
            {"id": "corr", "quantity": "rotation", "level": "C3-C4", "mode": "lateral_bending", "axis": "LB",
             "kind": "corridor", "x_label": "moment", "x_unit": "Nm", "y_unit": "deg", "sign_factor": -1, "src": "h",
             "points": [{"x": 0.0, "mean": 0.0, "lower": 0.0, "upper": 0.0, "scored": False},
                        {"x": 1.0, "mean": 2.0, "lower": 1.0, "upper": 4.0},
                        {"x": 2.0, "mean": 4.0, "lower": 2.0, "upper": 6.0}]},
            {"id": "rom", "quantity": "rom", "level": "C3-C4", "mode": "lateral_bending", "kind": "mean_sd",
             "x_label": "moment", "x_unit": "Nm", "y_unit": "deg", "src": "h", "gate": "soft",
             "points": [{"x": 1.0, "mean": 10.0, "sd": 2.0, "label": "total"}]},
            {"id": "ratio", "quantity": "ratio", "level": "C3-C4", "mode": "coupling", "kind": "mean_only",
             "x_label": "index", "x_unit": "1", "y_unit": "1", "src": "h", "tolerance_rel": 0.1,
             "tolerance_basis": "test", "points": [{"x": 0, "mean": 0.5, "label": "a"}, {"x": 1, "mean": 0.8, "label": "b"}]},
        ],
    }
    path = tmp_path / "hand.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    from headneck_cli.corridors import load_citations

    return load_corridor(path, load_citations(tmp_path / "citations.yaml"))


def test_compare_curve_interpolates_in_our_signs(hand_set):
    s = hand_set.get("corr")
    d = math.pi / 180
    assert [p.x for p in s.scored_points()] == [-1.0, -2.0]  # flipped to ours (+ = right)
    # model: rotation = 2 deg/Nm x moment, in SI; given unsorted, with a repeated zero
    mx = np.array([0.0, -2.0, -0.5, 0.0, -1.5])
    c = compare_curve(mx, 2.0 * d * mx, s, case="hand-case")
    assert [p.model for p in c.points] == pytest.approx([-2 * d, -4 * d])
    assert [p.within for p in c.points] == [True, True]
    assert c.case == "hand-case" and c.dataset == "hand" and c.gate == "hard" and c.y_unit == "rad"
    assert [p.ref_lower for p in c.points] == pytest.approx([-4 * d, -6 * d])  # bounds swap with the sign flip


def test_compare_curve_range_and_extrapolation(hand_set):
    s = hand_set.get("corr")
    d = math.pi / 180
    mx = np.array([-1.5, -1.0, 0.0])
    short = compare_curve(mx, 2.0 * d * mx, s)
    assert short.points[1].model is None and short.points[1].within is False  # -2 Nm not reached
    ext = compare_curve(mx, 2.0 * d * mx, s, max_extrapolation=0.5)
    assert ext.points[1].model == pytest.approx(-4 * d)
    with pytest.raises(ValueError):
        compare_curve([0.0, 1.0, 1.0], [0.0, 1.0, 2.0], s)  # two values at one load
    sc = score_comparisons([short])[0]
    assert (sc.points, sc.within) == (2, 1)


def test_compare_values_sd_and_tolerance(hand_set):
    d = math.pi / 180
    rom = compare_values([15.0 * d], hand_set.get("rom"))  # z = 2.5: outside soft k = 2
    assert rom.points[0].z == pytest.approx(2.5) and rom.points[0].within is False
    ratio = compare_values({"a": 0.54, "b": 0.9}, hand_set.get("ratio"))  # +8 % within 10 %, +12.5 % not
    assert [p.within for p in ratio.points] == [True, False]
    s = score_comparisons([ratio])[0]
    assert (s.points, s.within, s.score) == (2, 1, 0.5) and "tolerance" in s.method
    with pytest.raises(ValueError):
        compare_values([0.5], hand_set.get("ratio"))
    with pytest.raises(ValueError):
        compare_values({"zz": 0.5}, hand_set.get("ratio"))
