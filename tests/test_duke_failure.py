"""Duke female failure tests (duke_failure_c3c4_c5c6, duke_failure_o_c2): the reduction of a raw record
(derive/duke_failure.py) on synthetic records of known values, and the segments protocol's read-out on the seed
segment paths (the rotation from 5 to 10 N m, the first element failure)."""

import math

import numpy as np
import pytest

from derive import duke_failure as D
from headneck_cli.protocols.common import curve
from headneck_cli.protocols.segments import DUKE_DATASETS, DUKE_INCREMENT, FAILURE_RAMP, MOMENTS

DATASET = "duke_failure_c3c4_c5c6"


def _record(tmp_path, rows, name="b00001.006"):
    path = tmp_path / name
    path.write_text("".join(f"{a:.6f}\t{b:.6f}\n" for a, b in rows))
    return path


def test_reduction_of_a_known_extension_record(tmp_path):
    """Placeholder row dropped, signs set by the loading direction, rotation from the first frame, crossings linear
    between frames, failure at the largest moment (a one-frame drop-out before it is not a failure)."""
    angle = -4.0 - np.arange(12) * 1.0  # absolute start angle -4 deg, 1 deg per frame
    moment = -np.array([0.2, 1.0, 2.0, 4.0, 6.0, 8.0, 9.0, 3.0, 12.0, 14.0, 16.0, 6.0])
    path = _record(tmp_path, [(0.0, 0.0), *zip(angle, moment)])
    rot, mom = D.read_curve(path, swapped=False)
    assert rot[0] == 0.0 and mom[0] == pytest.approx(0.2) and len(rot) == 12
    r = D.reduce(rot, mom)
    assert r["failure_moment"] == pytest.approx(16.0) and r["failure_rotation"] == pytest.approx(10.0)
    assert r[5.0] == pytest.approx(3.5)  # between 4 N m (3 deg) and 6 N m (4 deg)
    assert r[10.0] == pytest.approx(7.0 + (10.0 - 3.0) / (12.0 - 3.0))  # first upward crossing, after the drop-out
    assert r["increment"] == pytest.approx(r[10.0] - r[5.0])


def test_swapped_columns_are_read_back(tmp_path):
    angle = np.linspace(-6.0, -20.0, 8)
    moment = -np.array([0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 11.0])
    path = _record(tmp_path, [(0.0, 0.0), *zip(moment, angle)])
    rot, mom = D.read_curve(path, swapped=True)
    assert mom.max() == pytest.approx(12.0) and rot[-1] == pytest.approx(14.0)
    straight = D.read_curve(path, swapped=False)[1]
    assert straight.max() == pytest.approx(20.0)  # read the wrong way round, the angle would pass for the moment


def _segments():
    from headneck_cli.corridors import load_all
    from headneck_cli.protocols import run_protocol
    from headneck_cli.specs.loader import load_spec

    return run_protocol("segments", load_spec(), load_all())


@pytest.fixture(scope="module")
def segments():
    return _segments()


def test_every_series_is_read_on_its_own_segment_path(segments):
    by_id = {c.id: c for c in segments.cases}
    got = [c for c in segments.comparisons if c.dataset in DUKE_DATASETS]
    assert sorted((c.level, c.mode, c.quantity) for c in got) == sorted(
        (lv, m, q) for lv in ("C0-C2", "C3-C4", "C5-C6") for m in ("flexion", "extension")
        for q in ("rotation_change", "failure_moment"))
    assert all(c.gate == "soft" and c.role == "validation" for c in got)
    for c in got:
        sign = -1.0 if c.mode == "extension" else 1.0
        seg = "C0-C1-C2" if c.level == "C0-C2" else c.level
        assert c.case == f"{seg} {'-' if sign < 0 else '+'}FLX"
        case = by_id[c.case]
        (p,) = c.points
        if c.quantity == "rotation_change":
            x, y = curve(case, c.level, "FLX")
            step = {round(v, 9): w for v, w in zip(x, y)}  # 5 and 10 N m are load steps: no interpolation
            lo, hi = (sign * m for m in DUKE_INCREMENT)
            assert p.model == pytest.approx(abs(step[hi] - step[lo]), rel=1e-12) and p.model > math.radians(1.0)
        else:
            loads = [abs(f.load) for f in case.failed_elements]
            assert p.model == (min(loads) if loads else None)


def test_flexion_extension_paths_go_on_towards_failure(segments):
    """Past the seed's 20 N m the flexion-extension paths continue to 80 N m or their collapse; other motions stop at
    20 N m (or their collapse). Every shipped segment has an element failure on both flexion-extension paths."""
    for c in segments.cases:
        if c.id.split()[0] not in ("C3-C4", "C5-C6", "C0-C1-C2") or c.id.split()[1][1:] not in ("FLX", "LB", "AR"):
            continue
        loads = [abs(st.load) for st in c.steps]
        path = MOMENTS + FAILURE_RAMP if c.id.endswith("FLX") else MOMENTS
        assert loads == path[:len(loads)] and (loads[-1] == path[-1] or c.collapse)
        if c.id.endswith("FLX"):
            assert c.failed_elements and loads[-1] > MOMENTS[-1]


def test_first_failure_follows_the_ligament_failure_deflection(segments, spec_copy):
    """The shipped C3-C4 fails first in flexion at 15 N m (its interspinous ligament); with every ligament's failure
    deflection halved, the segment's failure moment reported beside the specimens' falls."""
    import yaml

    from headneck_cli.corridors import load_all
    from headneck_cli.protocols import run_protocol
    from headneck_cli.specs.loader import load_spec

    def fm(out):
        (c,) = [c for c in out.comparisons if c.dataset == DATASET and c.level == "C3-C4" and c.mode == "flexion"
                and c.quantity == "failure_moment"]
        return c.points[0].model

    assert fm(segments) == pytest.approx(15.0)
    f = spec_copy / "ligaments.yaml"
    lig = yaml.safe_load(f.read_text())
    for el in lig["ligaments"]:
        if el.get("failure_deflection"):
            el["failure_deflection"]["value"] *= 0.5
    f.write_text(yaml.safe_dump(lig, sort_keys=False))
    weak = fm(run_protocol("segments", load_spec(spec_copy), load_all()))
    assert weak is not None and weak < 15.0
