"""Bad input gets one line naming file, field and reason, exit code 2, no traceback, nothing written."""

import os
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
    "malformed_yaml": ("discs.yaml", "discs:\n", "discs: [\n", "discs.yaml", "not valid YAML"),
    "missing_field": ("bodies.yaml", "  mass: {value: 0.22, unit: kg, src: seed_t1}\n", "", "bodies.yaml", "mass: missing required field"),
    "unknown_body": ("ligaments.yaml", "  - body: C3\n", "  - body: C9\n", "ligaments.yaml", "unknown body 'C9'"),
    "unit_mismatch": ("discs.yaml", "unit: N/mm, src: seed_t2}", "unit: deg, src: seed_t2}", "discs.yaml", "is a angle, this field needs a stiffness"),
    "negative_stiffness": ("discs.yaml", "{value: 62.0, unit: N/mm", "{value: -62.0, unit: N/mm", "discs.yaml", "must not be negative"),
    "non_monotonic_curve": ("ligaments.yaml", "y: [0.0, ", "y: [0.0, 500.0, ", "ligaments.yaml", "not monotonic"),
    "unknown_source": ("discs.yaml", "src: seed_t2}", "src: nowhere}", "discs.yaml", "source key 'nowhere'"),
    "negative_cartilage_modulus": ("contacts.yaml", "modulus: {value: 0.76,", "modulus: {value: -0.76,", "contacts.yaml",
                                   "pairs[0].cartilage: modulus: must be positive"),
    "cartilage_area_in_mm": ("contacts.yaml", "unit: mm^2, src: facet_cartilage_area}", "unit: mm, src: facet_cartilage_area}",
                             "contacts.yaml", "area: unit 'mm' is a length"),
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


# ------------------------------------------------------------------------------------------------ issue 10 classes
def one_line_exit_2(out, *needles):
    """The promised answer to bad input: exit 2, one line on stderr naming what is wrong, no traceback."""
    assert out.returncode == 2, (out.returncode, out.stdout, out.stderr)
    assert "Traceback" not in out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1, out.stderr
    for n in needles:
        assert n in lines[0], (n, lines[0])
    return lines[0]


def leftovers(folder: Path) -> list[str]:
    """Staging folders or temp files a command left behind."""
    return [p.name for p in folder.rglob("*") if ".headneck-staging-" in p.name or p.name.endswith(".tmp")]


SPEC_CASES = {  # id: (file, old text, new text, expected pieces of the error line)
    "nan_in_table": ("ligaments.yaml", "y: [0.0, ", "y: [0.0, .nan, ", ["ligaments.yaml", "finite"]),
    "inf_in_table": ("discs.yaml", "y: [0.0, ", "y: [0.0, .inf, ", ["discs.yaml", "finite"]),
    "huge_mass": ("bodies.yaml", "mass: {value: 0.22, unit: kg", "mass: {value: 1.0e+308, unit: kg", ["bodies.yaml", "mass", "plausible range"]),
    "huge_origin": ("bodies.yaml", "origin: {value: [", "origin: {value: [1.0e+308, ", ["bodies.yaml", "origin"]),
    "huge_stiffness": ("discs.yaml", "{value: 62.0, unit: N/mm", "{value: 1.0e+300, unit: N/mm", ["discs.yaml", "plausible range"]),
    "bool_for_number": ("discs.yaml", "{value: 62.0, unit: N/mm", "{value: true, unit: N/mm", ["discs.yaml", "valid number"]),
    "bool_for_count": ("muscles.yaml", "motor_units_slow: 4", "motor_units_slow: true", ["muscles.yaml", "motor_units_slow", "valid integer"]),
    "negative_pcsa": ("muscles.yaml", "pcsa: {value: 1.95, unit: cm^2", "pcsa: {value: -1.95, unit: cm^2", ["muscles.yaml", "pcsa", "positive"]),
    "unitless_pcsa": ("muscles.yaml", "pcsa: {value: 1.95, unit: cm^2", "pcsa: {value: 1.95, unit: '1'", ["muscles.yaml", "pcsa", "needs a area"]),
    "fascicle_as_angle": ("muscles.yaml", "optimal_fascicle_length: {value: 44.246, unit: mm", "optimal_fascicle_length: {value: 44.246, unit: deg",
                          ["muscles.yaml", "optimal_fascicle_length", "needs a length"]),
    "slow_fraction_over_1": ("muscles.yaml", "slow_fraction: {value: 47.606, unit: '%'", "slow_fraction: {value: 147.6, unit: '%'", ["muscles.yaml", "slow_fraction", "at most"]),
    "site_unit_less": ("ligaments.yaml", "unit: mm", "unit: kg", ["ligaments.yaml", "needs a length"]),
    # optional fields carry the same unit and sign checks (an optional Dim once went unchecked: a zero reference
    # moment reached the disc law as a division by zero)
    "zero_toe_reference_moment": ("discs.yaml", "toe_reference_moment: {value: 1.8, unit: N m", "toe_reference_moment: {value: 0.0, unit: N m",
                                  ["discs.yaml", "toe_reference_moment", "positive"]),
    "toe_reference_moment_as_length": ("discs.yaml", "toe_reference_moment: {value: 1.8, unit: N m", "toe_reference_moment: {value: 1.8, unit: mm",
                                       ["discs.yaml", "toe_reference_moment", "needs a moment"]),
    # a zero direction once reached the builder as a division by zero: NaN geometry, a Python RuntimeWarning and
    # MuJoCo's "XML contains a 'NaN'" naming neither file nor field
    "zero_plate_normal": ("contacts.yaml", "normal: {value: [-0.874587, 0.016602, 0.484585]", "normal: {value: [0.0, 0.0, 0.0]",
                          ["contacts.yaml", "normal", "direction"]),
    "duplicate_yaml_key": ("bodies.yaml", "  mass: {value: 0.22, unit: kg, src: seed_t1}\n",
                           "  mass: {value: 0.22, unit: kg, src: seed_t1}\n  mass: {value: 0.5, unit: kg, src: seed_t1}\n",
                           ["bodies.yaml", "duplicate key 'mass'"]),
}


@pytest.mark.parametrize("case", sorted(SPEC_CASES))
def test_values_yaml_accepts_but_the_model_cannot_use(case, spec_copy):
    fname, old, new, needles = SPEC_CASES[case]
    edit(spec_copy / fname, old, new)
    if "table" in case:  # keep x and y the same length
        edit(spec_copy / fname, "x: [0.0, ", "x: [0.0, 0.0001, ")
    one_line_exit_2(run("spec", "check", str(spec_copy)), *needles)


@pytest.mark.parametrize("fname,key", [("discs.yaml", "discs"), ("ligaments.yaml", "ligaments"), ("contacts.yaml", "pairs"),
                                       ("muscles.yaml", "elements"), ("muscles.yaml", "groups")])
def test_duplicate_element_names(spec_copy, fname, key):
    import yaml

    path = spec_copy / fname
    data = yaml.safe_load(path.read_text())
    items = data[key]
    field = "name" if "name" in items[0] else "upper"  # a disc is named by its two bodies
    for k in ("name",) if field == "name" else ("upper", "lower"):
        items[1][k] = items[0][k]
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    one_line_exit_2(run("spec", "check", str(spec_copy)), fname, f"{key}[1].{field}", "used twice")


def test_zero_length_ligament(spec_copy):
    import yaml

    path = spec_copy / "ligaments.yaml"
    data = yaml.safe_load(path.read_text())
    lg = data["ligaments"][0]
    lg["path"][1]["pos"] = dict(lg["path"][0]["pos"])
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    one_line_exit_2(run("spec", "check", str(spec_copy)), "ligaments.yaml", "ligaments[0].path", "zero or too short")


def test_non_utf8_spec_file(spec_copy):
    path = spec_copy / "discs.yaml"
    path.write_bytes(path.read_bytes().replace(b"Nightingale", b"Nightingal\xe9", 1))
    one_line_exit_2(run("spec", "check", str(spec_copy)), "discs.yaml", "not a UTF-8")


@pytest.mark.parametrize("fname,content", [("citations.yaml", "- a\n- b\n"), ("citations.yaml", "seed: [1, 2]\n"),
                                           ("bodies.yaml", "- 1\n"), ("discs.yaml", "just text\n"), ("contacts.yaml", "")])
def test_wrong_top_level_type(spec_copy, fname, content):
    (spec_copy / fname).write_text(content)
    one_line_exit_2(run("spec", "check", str(spec_copy)), fname)


def test_validate_and_spec_check_share_one_validation(spec_copy, tmp_path):
    """A spec refused by `spec check` is refused by every command that reads a spec, with the same line."""
    edit(spec_copy / "muscles.yaml", "pcsa: {value: 1.95, unit: cm^2", "pcsa: {value: -1.95, unit: cm^2")
    line = one_line_exit_2(run("spec", "check", str(spec_copy)), "pcsa")
    for cmd in (["validate", "segments"], ["validate", "all"], ["simulate", "--duration", "0.01"]):
        out = run(*cmd, "--spec", str(spec_copy), "--out", str(tmp_path / "out"))
        assert one_line_exit_2(out) == line, cmd
    assert not (tmp_path / "out").exists()
    out = run("model", "export", "--spec", str(spec_copy), "--out", str(tmp_path / "m.xml"))
    assert one_line_exit_2(out) == line and not (tmp_path / "m.xml").exists()


def test_activate_without_muscles(spec_copy, tmp_path):
    (spec_copy / "muscles.yaml").unlink()
    out = run("simulate", "--duration", "0.01", "--activate", "all=1", "--spec", str(spec_copy), "--out", str(tmp_path / "o"))
    one_line_exit_2(out, "--activate", "no muscles")
    assert not (tmp_path / "o").exists()


def test_mujoco_warnings_captured_not_printed(tmp_path):
    """A MuJoCo warning goes to headneck (mjlog), not to stderr or a MUJOCO_LOG.TXT in the working folder."""
    code = ("import numpy as np, mujoco\n"
            "from headneck_cli import mjlog\n"
            "from headneck_cli.build import build\n"
            "from headneck_cli.specs.loader import load_spec\n"
            "c = build(load_spec())\n"
            "d = mujoco.MjData(c.model); d.qpos[:] = np.nan\n"
            "mujoco.mj_step(c.model, d)\n"
            "print(len(mjlog.messages), mjlog.messages[0] if mjlog.messages else '')\n"
            "try:\n    mjlog.check('simulation')\nexcept Exception as e:\n    print(type(e).__name__, e)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stderr == "" and not (tmp_path / "MUJOCO_LOG.TXT").exists(), out.stderr
    first, second = out.stdout.splitlines()
    assert int(first.split()[0]) >= 1 and "QPOS" in first.upper()
    assert second.startswith("HeadneckError simulation: MuJoCo warned:")


# ---- output problems: all or nothing
def test_failed_command_creates_no_out_folder(spec_copy, tmp_path):
    edit(spec_copy / "discs.yaml", "{value: 62.0, unit: N/mm", "{value: -62.0, unit: N/mm")
    out_dir = tmp_path / "new" / "nested" / "results"
    one_line_exit_2(run("validate", "segments", "--spec", str(spec_copy), "--out", str(out_dir)))
    assert not (tmp_path / "new").exists() and leftovers(tmp_path) == []


def test_result_name_taken_by_a_folder(tmp_path):
    out_dir = tmp_path / "results"
    (out_dir / "segments.json").mkdir(parents=True)
    (out_dir / "old.txt").write_text("kept")
    one_line_exit_2(run("validate", "segments", "--out", str(out_dir)), "segments.json", "folder is in the way")
    assert sorted(p.name for p in out_dir.iterdir()) == ["old.txt", "segments.json"]
    assert leftovers(tmp_path) == []


def test_model_export_onto_a_folder(tmp_path):
    (tmp_path / "model.xml").mkdir()
    one_line_exit_2(run("model", "export", "--out", str(tmp_path / "model.xml")), "model.xml", "is a folder")
    one_line_exit_2(run("model", "export", "--out", str(tmp_path / "nope" / "model.xml")), "folder does not exist")
    assert not (tmp_path / "nope").exists() and leftovers(tmp_path) == []


def test_full_disk_leaves_nothing(tmp_path, monkeypatch):
    """ENOSPC while writing: one line, exit 2, no partial folder or temp file (in-process: the write is made to fail)."""
    import errno

    from typer.testing import CliRunner

    from headneck_cli.cli import app
    from headneck_cli.results import ProtocolResult

    def full(self, path):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))

    monkeypatch.setattr(ProtocolResult, "write", full)
    out_dir = tmp_path / "results"
    res = CliRunner().invoke(app, ["validate", "segments", "--out", str(out_dir)])
    assert res.exit_code == 2, res.output
    assert "No space left on device" in res.output and "Traceback" not in res.output
    assert not out_dir.exists() and leftovers(tmp_path) == []


def test_report_failure_keeps_the_old_report(tmp_path):
    """A report that cannot be written completely changes nothing (no new report.pdf beside an old index.html)."""
    import shutil

    res = tmp_path / "results"
    shutil.copytree(Path(__file__).parent / "fixtures" / "results_small", res)
    (res / "index.html").mkdir()  # a folder where the report goes
    one_line_exit_2(run("report", "--results", str(res)), "index.html")
    assert not (res / "report.pdf").exists() and leftovers(tmp_path) == []


# ---- files that are read, not specs
def test_gate_nested_thousands_deep(tmp_path):
    import shutil

    res = tmp_path / "results"
    shutil.copytree(Path(__file__).parent / "fixtures" / "results_small", res)
    gate = tmp_path / "gate.yaml"
    for depth in (60, 5000):  # beyond our limit (50); beyond libyaml's own
        gate.write_text("version: 1\nmodel_state: deep\ndatasets: " + "[" * depth + "]" * depth + "\n")
        one_line_exit_2(run("check", "--results", str(res), "--gate", str(gate)), "gate.yaml", "nest")
    gate.write_text("version: 1\nversion: 2\nmodel_state: dup\ndatasets: {}\n")
    one_line_exit_2(run("check", "--results", str(res), "--gate", str(gate)), "gate.yaml", "duplicate key 'version'")


@pytest.mark.parametrize("name", ["../outside.json", "/etc/passwd", "sub/segments.json", ".."])
def test_run_json_pointing_outside_its_folder(tmp_path, name):
    import json
    import shutil

    res = tmp_path / "results"
    shutil.copytree(Path(__file__).parent / "fixtures" / "results_small", res)
    manifest = json.loads((res / "run.json").read_text())
    first = next(iter(manifest["protocols"]))
    (tmp_path / "outside.json").write_text((res / manifest["protocols"][first]["file"]).read_text())
    manifest["protocols"][first]["file"] = name
    (res / "run.json").write_text(json.dumps(manifest))
    one_line_exit_2(run("check", "--results", str(res)), "run.json", f"protocols.{first}.file", "not a file name inside")


@pytest.mark.parametrize("inertia", [[0.0, 0.0, 0.0, 0.0], [1.0, 1.0, 5.0, 0.0], [1.0, 1.0, 1.0, 2.0]])
def test_unphysical_inertia(spec_copy, inertia):
    import yaml

    path = spec_copy / "bodies.yaml"
    data = yaml.safe_load(path.read_text())
    data["bodies"][2]["inertia"]["value"] = inertia
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    one_line_exit_2(run("spec", "check", str(spec_copy)), "bodies.yaml", "bodies[2].inertia", "not a physical inertia")


def test_error_message_is_always_one_line():
    from headneck_cli.errors import HeadneckError

    msg = HeadneckError("MuJoCo said: Error: bad\nElement name 'T1', id 1\n", file="spec", field="x").message
    assert msg == "spec: x: MuJoCo said: Error: bad / Element name 'T1', id 1"


def test_unstable_simulation_one_line_no_mujoco_log(spec_copy, tmp_path):
    """Masses of 1 ug make the dynamic run blow up: MuJoCo's warning becomes the one error line; nothing on stderr
    besides, no MUJOCO_LOG.TXT in the working folder, no --out folder."""
    import yaml

    path = spec_copy / "bodies.yaml"
    data = yaml.safe_load(path.read_text())
    for b in data["bodies"]:
        b["mass"]["value"] = 1e-9
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    out = subprocess.run([sys.executable, "-m", "headneck_cli", "simulate", "--duration", "0.02", "--spec", str(spec_copy),
                          "--out", str(tmp_path / "o")], capture_output=True, text=True, cwd=tmp_path)
    one_line_exit_2(out, "MuJoCo warn")
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists() and not (tmp_path / "o").exists()


def test_outputs_get_ordinary_permissions(tmp_path):
    """Staging must not leak its private modes (mkstemp 0600, mkdtemp 0700) into the results."""
    umask = os.umask(0o022)
    try:
        assert run("model", "export", "--out", str(tmp_path / "m.xml")).returncode == 0
    finally:
        os.umask(umask)
    assert (tmp_path / "m.xml").stat().st_mode & 0o777 == 0o644


def test_spec_without_a_zero_load_equilibrium_exits_2_and_writes_nothing(spec_copy, tmp_path):
    """A spec that passes its checks but gives the solver no equilibrium at zero load (found by the rescaled-spec
    fuzz test: an atlanto-axial cap 30x its radius overlaps its counterpart at the initial posture) gets one line
    naming the spec and the set-up, not an IndexError."""
    edit(spec_copy / "contacts.yaml", "radius: {value: 28.4389, unit: mm", "radius: {value: 853.167, unit: mm")
    out = tmp_path / "results"
    one_line_exit_2(run("validate", "segments", "--spec", str(spec_copy), "--out", str(out)),
                    str(spec_copy), "C0-C1-C2", "no equilibrium at zero load")
    assert not out.exists()
