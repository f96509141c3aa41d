"""Muscles in the dynamic model: onset delay, no warnings with muscles, bad activation input."""

import subprocess
import sys

import mujoco
import numpy as np
import pytest

from headneck_cli.build import build
from headneck_cli.errors import HeadneckError
from headneck_cli.muscles import MuscleSystem, parse_activation
from headneck_cli.solve.dynamic import Simulation
from headneck_cli.specs.loader import load_spec


@pytest.fixture(scope="module")
def spec():
    return load_spec()


def _sim(spec, acts):
    c = build(spec, gravity=(0.0, 0.0, 0.0), contact_mode="dynamic")
    sim = Simulation(c)
    mujoco.mj_fwdPosition(c.model, sim.data)
    sim.muscles = MuscleSystem.create(c, sim.data, parse_activation(acts, [g.name for g in spec.muscle_groups]))
    return c, sim


def test_model_with_muscles_steps_without_warnings(spec):
    c, sim = _sim(spec, [])
    assert len(c.muscles) == 138 and len({m.group for m in c.muscles}) == 18
    sim.step(2000)  # 0.1 s, all muscles passive
    assert sim.warnings() == {}
    assert np.all(np.isfinite(sim.data.qpos))
    assert np.max(sim.muscles.tension) < 5.0  # passive only


def test_onset_delay_is_a_step_change(spec):
    c, sim = _sim(spec, ["sternomastoid=1@0.02"])
    sel = np.array([m.group == "sternomastoid" for m in c.muscles])
    sim.step(int(0.019 / c.model.opt.timestep))
    before = sim.muscles.tension[sel].max()
    sim.step(int(0.081 / c.model.opt.timestep))  # t = 0.1 s, 80 ms after onset (measured 36 N of F0 = 82 N)
    after = sim.muscles.tension[sel].max()
    assert before < 1.0 and after > 20.0
    assert sim.muscles.tension[~sel].max() < 5.0  # other groups stay passive
    assert sim.warnings() == {}


@pytest.mark.parametrize("item,reason", [("nosuch=1", "unknown muscle group"), ("trapezius=1.5", "must lie in 0-1"),
                                         ("trapezius=1@-0.01", "must be >= 0 s"), ("trapezius", "expected GROUP=LEVEL")])
def test_bad_activation(spec, item, reason):
    with pytest.raises(HeadneckError, match=reason):
        parse_activation([item], [g.name for g in spec.muscle_groups])


def test_simulate_cli_bad_activation_exits_2(tmp_path):
    out = subprocess.run([sys.executable, "-m", "headneck_cli", "simulate", "--activate", "trapezius=2", "--out", str(tmp_path)],
                         capture_output=True, text=True)
    assert out.returncode == 2 and "must lie in 0-1" in out.stderr and "Traceback" not in out.stderr
    assert not (tmp_path / "simulate.json").exists()
