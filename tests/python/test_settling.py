"""The settling time is defined on transient roads only (docs/model.md section 7):
None in Result.metrics on a sine or ISO road (summary.json's null), a number on a
bump; an objective on it over a sine road is refused."""
import math

import pytest

import afcis

HEAD = '[study]\nname = "settling"\n[simulation]\nduration = 2.0\n'
TUNE = ('[study]\nname = "settling"\nkind = "tune"\n[road]\ntype = "sine"\n'
        '[objective]\nweights = { settling_time = 1.0 }\n'
        '[tune]\nmax_evals = 4\n[[tune.variables]]\npath = "controller.kp"\nlower = 5000.0\nupper = 60000.0\n')


@pytest.mark.parametrize("road", ['type = "sine"', 'type = "iso8608"'])
def test_no_settling_time_on_a_sine_or_iso_road(road):
    metrics = afcis.simulate(afcis.load_study(HEAD + "[road]\n" + road + "\n")).metrics
    assert metrics["settling_time"] is None
    assert math.isfinite(metrics["rms_body_acc"])


def test_settling_time_on_a_bump():
    assert afcis.simulate(afcis.load_study(HEAD)).metrics["settling_time"] > 0.5


def test_a_settling_objective_on_a_sine_road_is_refused():
    with pytest.raises(ValueError, match="settling_time is defined on transient roads only"):
        afcis.objective(afcis.load_study(TUNE))
