"""The package's API beyond the CLI comparisons: loading from text, overrides
and set(), resolved(), a diverged simulation as a result, pandas, errors of
simulate_many and objective, Ctrl-C."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import afcis
from conftest import STUDIES

AFC = STUDIES / "paper_2008" / "afc.toml"


def test_load_from_text_with_overrides_equals_load_from_file():
    text = AFC.read_text()
    a = afcis.load_study(text, {"controller.kp": 25000, "shaper.type": "zv"})
    b = afcis.load_study(str(AFC), ["controller.kp=25000", "shaper.type=zv"])
    assert a.source == "<string>" and b.source == str(AFC)
    assert a.kind == b.kind == "simulate" and a.name == b.name == "paper_2008_afc"
    assert a.resolved() == b.resolved()
    assert a.resolved()["controller"]["kp"] == 25000.0
    assert afcis.simulate(a).metrics == afcis.simulate(b).metrics


def test_set_is_an_override_and_a_bad_one_changes_nothing():
    s = afcis.load_study(AFC)
    s.set("controller.kd", 1500.0)
    assert s.overrides == ["controller.kd=1500.0"]
    assert s.resolved()["controller"]["kd"] == 1500.0
    with pytest.raises(afcis.StudyError, match=r"--set controller.rate=-5: must be > 0 Hz"):
        s.set("controller.rate", -5)
    assert s.overrides == ["controller.kd=1500.0"]
    assert "kd = 1500" in s.resolved_toml()


def test_a_diverged_simulation_is_a_result():
    # tests/simulator_test.cc's divergent loop: absurd force gain, AFC estimate, too fast a valve
    s = afcis.load_study(AFC, {"controller.force_gain": 1.0, "controller.mass_estimate": 5000.0,
                               "simulation.substeps": 1, "actuator.valve_time_constant": 1e-5})
    r = afcis.simulate(s)
    assert r.diverged and r.reason and r.divergence_time < 5.0
    assert r.rows < 5001 and len(r.trace["time_s"]) == r.rows


def test_to_pandas():
    pandas = pytest.importorskip("pandas")
    r = afcis.simulate(afcis.load_study(AFC))
    frame = r.to_pandas()
    assert isinstance(frame, pandas.DataFrame) and list(frame.columns) == r.columns
    assert np.array_equal(frame["body_acc_mps2"].to_numpy(), r.trace["body_acc_mps2"])


def test_simulate_many_bad_points_raise_study_errors():
    s = afcis.load_study(AFC)
    with pytest.raises(afcis.StudyError, match=r'points\["controller.nope"\]: not a study key'):
        afcis.simulate_many(s, {"controller.nope": [1.0]})
    with pytest.raises(afcis.StudyError, match=r'points\["controller.kp"\]\[1\] = -1: must be'):
        afcis.simulate_many(s, {"controller.kp": [1.0, -1.0]})
    with pytest.raises(afcis.StudyError, match="one value per point"):
        afcis.simulate_many(s, {"controller.kp": [1.0, 2.0], "controller.kd": [1.0]})
    with pytest.raises(afcis.StudyError, match=r'shaper.frequency = 600: must be < controller.rate / 2'):
        afcis.simulate_many(s, {"shaper.type": ["zv"], "shaper.frequency": [600.0]})
    with pytest.raises(afcis.StudyError, match=r'points\["shaper.type"\]\[0\] = "zzv"'):
        afcis.simulate_many(s, {"shaper.type": ["zzv"]})


def test_simulate_many_categorical_and_numeric_text():
    s = afcis.load_study(AFC)
    got = afcis.simulate_many(s, {"shaper.type": ["none", "zvdd", "none"], "controller.kp": ["20000", "20000", "30000"]})
    assert got["rms_body_acc"].shape == (3,) and got["feasible"].dtype == bool
    one = afcis.simulate_many(s, {"shaper.type": ["zvdd"]})
    assert one["rms_body_acc"][0] == got["rms_body_acc"][1]
    plain = afcis.simulate(afcis.load_study(AFC))
    assert got["rms_body_acc"][0] == plain.metrics["rms_body_acc"]  # the streaming form equals the trace form here


def test_mass_estimate_column_and_metric():
    # A car 50 kg heavier than the design's M' = 290 kg: RLS follows it (docs/model.md 2.1).
    s = afcis.load_study(AFC, {"controller.mass_estimate": 290.0, "vehicle.sprung_mass": 340.0,
                               "controller.mass_estimator": "rls"})
    r = afcis.simulate(s)
    m = r.trace["mass_estimate_kg"]
    assert r.columns[-1] == "mass_estimate_kg" and m[0] == 290.0
    assert abs(m[-1] - 340.0) < 0.34 and r.metrics["final_mass_estimate"] == m[-1]
    fixed = afcis.simulate(afcis.load_study(AFC))
    assert (fixed.trace["mass_estimate_kg"] == fixed.trace["mass_estimate_kg"][0]).all()
    many = afcis.simulate_many(s, {"controller.mass_estimator": ["fixed", "rls", "nn"]})
    assert many["final_mass_estimate"][0] == 290.0
    assert many["final_mass_estimate"][1] == r.metrics["final_mass_estimate"]
    with pytest.raises(afcis.StudyError, match=r'controller.mass_estimator=rls: applies to controller.type = "pd_afc" only, not to "pd"'):
        afcis.load_study(AFC, {"controller.type": "pd", "controller.mass_estimator": "rls"})


def test_objective_needs_a_tune_study():
    with pytest.raises(afcis.StudyError):
        afcis.objective(afcis.load_study(AFC))
    f = afcis.objective(afcis.load_study(STUDIES / "tune_afcis.toml"))
    assert f.names == ["controller.kp", "controller.kd", "controller.mass_estimate", "shaper.frequency"]
    assert f.bounds[0] == (2000.0, 100000.0) and f.log_scale == [True, True, False, False]
    assert f.x0 == [20000.0, 1000.0, 290.0, 1.32]
    with pytest.raises(ValueError):
        f([1.0, 2.0])
    e = f.evaluate(f.x0)
    assert set(e) >= {"objective", "constraints", "merit", "feasible", "diverged", "metrics"}


def test_ctrl_c_interrupts_simulate_many():
    s = afcis.load_study(AFC)
    points = {"controller.kp": np.linspace(5000, 50000, 20000)}  # seconds of work
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        afcis.simulate_many(s, points, jobs=2)
    elapsed = time.perf_counter() - t0
    timer.join()
    assert elapsed < 3.0, elapsed


def test_ctrl_c_interrupts_a_run_and_marks_it(tmp_path):
    s = afcis.load_study(STUDIES / "tune_afcis.toml", {"tune.max_evals": 100000, "tune.xtol_rel": 0, "tune.ftol_rel": 0,
                                                     "tune.starts": 1})
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        afcis.run(s, out=tmp_path / "run", results=tmp_path / "results", jobs=1)
    timer.join()
    import json
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["status"] == "interrupted"
