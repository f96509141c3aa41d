"""Duke female flexibility tests (duke_flexibility_female): the reduction of a raw record (derive/duke_flexibility.py)
on a synthetic record, and the segments protocol's read-out on the seed segment paths."""

import numpy as np
import pytest

from derive import duke_flexibility as D
from headneck_cli.protocols.common import curve

DATASET = "duke_flexibility_female"


def test_rotation_between_the_measured_points_of_each_side(tmp_path):
    path = tmp_path / "b00001.001"
    rows = [(-6.0, -3.5), (-5.0, -2.5), (-4.0, -1.5), (0.0, 0.0), (8.0, 1.5), (10.0, 2.5), (11.0, 3.2)]
    path.write_text("".join(f"{a:.6f}\t{m:.6f}\n" for a, m in rows))
    angle, moment = D.read_points(path)
    assert D.rotation_at(angle, moment, 2.0) == pytest.approx(9.0)
    assert D.rotation_at(angle, moment, 3.0) == pytest.approx(10.0 + 0.5 / 0.7)
    assert D.rotation_at(angle, moment, -2.0) == pytest.approx(-4.5)  # the extension side only
    assert D.rotation_at(angle, moment, 1.0) == pytest.approx(8.0 / 1.5)  # from the neutral point
    assert D.rotation_at(angle, moment, 3.5) is None and D.rotation_at(angle, moment, -4.0) is None  # not reached


@pytest.fixture(scope="module")
def segments():
    from headneck_cli.corridors import load_all
    from headneck_cli.protocols import run_protocol
    from headneck_cli.specs.loader import load_spec

    return run_protocol("segments", load_spec(), load_all())


def test_every_series_is_read_on_its_own_segment_path(segments):
    by_id = {c.id: c for c in segments.cases}
    got = [c for c in segments.comparisons if c.dataset == DATASET]
    assert sorted((c.level, c.mode) for c in got) == sorted(
        (lv, m) for lv in ("C0-C2", "C3-C4", "C5-C6") for m in ("flexion", "extension"))
    assert all(c.gate == "soft" and c.quantity == "rotation" for c in got)
    for c in got:
        sign = -1.0 if c.mode == "extension" else 1.0
        seg = "C0-C1-C2" if c.level == "C0-C2" else c.level
        assert c.case == f"{seg} {'-' if sign < 0 else '+'}FLX"
        x, y = curve(by_id[c.case], c.level, "FLX")
        order = np.argsort(x)
        assert [abs(p.x) for p in c.points] == ([2.0] if c.level == "C0-C2" else [2.0, 3.0])
        for p in c.points:
            assert sign * p.x > 0 and sign * p.ref_mean > 0 and sign * p.model > 0
            assert p.model == pytest.approx(float(np.interp(p.x, np.array(x)[order], np.array(y)[order])), rel=1e-12)
