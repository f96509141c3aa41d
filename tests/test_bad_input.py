"""Bad input gets one line naming file, field and reason, exit code 2, no traceback, nothing written."""

import re
import subprocess
import sys
from pathlib import Path

import pytest


def run(*args):
    return subprocess.run([sys.executable, "-m", "headneck_cli", *args], capture_output=True, text=True)


def edit(path: Path, old: str, new: str, count: int = 1) -> None:
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, count))


CASES = {
    "malformed_yaml": ("discs.yaml", "discs:\n", "discs: [\n", "discs.yaml", "malformed YAML"),
    "missing_field": ("bodies.yaml", "  mass: {value: 0.22, unit: kg, src: seed_t1}\n", "", "bodies.yaml", "mass: missing required field"),
    "unknown_body": ("ligaments.yaml", "  - body: C3\n", "  - body: C9\n", "ligaments.yaml", "unknown body 'C9'"),
    "unit_mismatch": ("discs.yaml", "unit: N/mm, src: seed_t2}", "unit: deg, src: seed_t2}", "discs.yaml", "is a angle, this field needs a stiffness"),
    "negative_stiffness": ("discs.yaml", "{value: 62.0, unit: N/mm", "{value: -62.0, unit: N/mm", "discs.yaml", "must not be negative"),
    "non_monotonic_curve": ("ligaments.yaml", "y: [0.0, ", "y: [0.0, 500.0, ", "ligaments.yaml", "not monotonic"),
    "unknown_source": ("discs.yaml", "src: seed_t2}", "src: nowhere}", "discs.yaml", "source key 'nowhere'"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_spec_check_rejects_broken_copy(case, spec_copy, tmp_path):
    fname, old, new, where, reason = CASES[case]
    edit(spec_copy / fname, old, new)
    if case == "non_monotonic_curve":  # keep x and y the same length
        edit(spec_copy / fname, "x: [0.0, ", "x: [0.0, 0.0001, ")
    out = run("spec", "check", str(spec_copy))
    assert out.returncode == 2, out.stdout + out.stderr
    assert "Traceback" not in out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1, out.stderr
    assert where in lines[0] and reason in lines[0], lines[0]


def test_validate_on_broken_spec_writes_nothing(spec_copy, tmp_path):
    edit(spec_copy / "discs.yaml", "{value: 62.0, unit: N/mm", "{value: -62.0, unit: N/mm")
    out_dir = tmp_path / "results"
    out = run("validate", "segments", "--spec", str(spec_copy), "--out", str(out_dir))
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert not out_dir.exists() or not any(out_dir.iterdir())


def test_unwritable_output_folder(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    out = run("validate", "segments", "--out", str(blocker / "sub"))
    assert out.returncode == 2 and "not writable" in out.stderr and "Traceback" not in out.stderr


def test_missing_spec_folder(tmp_path):
    out = run("spec", "check", str(tmp_path / "nope"))
    assert out.returncode == 2 and re.search(r"nope: spec folder not found", out.stderr)
