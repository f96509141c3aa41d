"""Golden results: an unintended model or solver change fails here. Tolerances: 1e-6 m and 1e-5 rad (0.0006 deg)
on displacements, 1e-4 relative on strength moments -- two orders below a 1 % change of any stiffness or geometry,
and above the equilibrium solver's own 1e-6 N / N m residual tolerance. After an intended change regenerate with
`python tests/golden/make_golden.py` and say why in the commit."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent / "golden"))
from make_golden import key_results  # noqa: E402

GOLDEN = json.loads((Path(__file__).parent / "golden" / "key_results.json").read_text())


@pytest.fixture(scope="module")
def now():
    return key_results()


def test_spec_unchanged(now):
    assert now["spec_hash"] == GOLDEN["spec_hash"], "the shipped spec changed: regenerate the golden file if intended"


def test_key_results_match_golden(now):
    assert set(now) == set(GOLDEN)
    for key, ref in GOLDEN.items():
        if key == "spec_hash":
            continue
        for comp, v in ref.items():
            if key == "strength":
                assert now[key][comp] == pytest.approx(v, rel=1e-4), (key, comp)
            else:
                tol = 1e-6 if comp in ("AS", "LS", "TNS") else 1e-5
                assert now[key][comp] == pytest.approx(v, abs=tol), (key, comp)
