"""Every study a run writes back reproduces the row it reports (README "Derived values").

A property test over randomised studies of cars that are not the paper's: derived
and explicit shapers, the closed-loop design, a payload scenario, constraints. Each
kind is run with the real CLI; every written study (tuned.toml, scenarios/*/
{initial,tuned}.toml, front/NNN.toml, knee.toml) is simulated again with
`afcis simulate` and with the Python API, and must give the metrics of its row bit
for bit; the best history.csv row is the reported tuned result; a sweep point and
`simulate_many` at a point equal `simulate` of the study with the point's values set.
"""
import math
import random

import pytest

import afcis
from conftest import read_csv, read_json

SHAPERS = ["zv", "zvd", "zvdd", "ei"]
METRICS = ["rms_body_acc", "max_susp_defl", "iso2631_wk_rms", "rms_tyre_defl", "max_tyre_load_ratio",
           "peak_force", "mode_psd_db"]


def random_car(rng):
    """A car of its own: masses, spring, damper, tyre, travel."""
    return {"sprung_mass": rng.choice([220, 250, 310, 400]), "unsprung_mass": rng.choice([30, 35, 45]),
            "spring_stiffness": rng.choice([15000, 18000, 24000]), "damping": rng.choice([900, 1200, 1600]),
            "tyre_stiffness": rng.choice([160000, 180000, 220000]), "deflection_limit": 0.06}


def toml_section(name, keys):
    lines = [f"[{name}]"]
    for key, value in keys.items():
        lines.append(f"{key} = {value!r}" if not isinstance(value, str) else f'{key} = "{value}"')
    return "\n".join(lines) + "\n"


def base_text(rng, name, kind, closed_loop, unilateral=False):
    car = random_car(rng)
    if unilateral:
        car["tyre_contact"] = "unilateral"
    shaper = {"type": rng.choice(SHAPERS)}
    if closed_loop:
        shaper["design"] = "closed_loop"
    return (toml_section("study", {"name": name, "kind": kind}) + toml_section("vehicle", car) +
            toml_section("controller", {"kp": rng.choice([15000.0, 20000.0, 26000.0]), "kd": 1000.0}) +
            toml_section("shaper", shaper) + toml_section("road", {"type": "bump", "height": 0.05}) +
            toml_section("simulation", {"duration": 1.5})), car


VARIABLES = """
[[tune.variables]]
path = "controller.kp"
lower = 8000.0
upper = 50000.0
scale = "log"

[[tune.variables]]
path = "controller.kd"
lower = 300.0
upper = 2500.0
"""


def close(a, b):
    """Bit for bit, up to the 17 significant digits the files carry."""
    if a is None or b is None:
        return a is b
    return a == b or math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-300)


def assert_reproduces(cli, study_file, expected, out_dir, label):
    """`afcis simulate` and afcis.simulate of `study_file` give the metrics `expected`."""
    cli("simulate", study_file, "--out", out_dir, "--quiet")
    by_cli = read_json(out_dir / "summary.json")["metrics"]
    by_python = afcis.simulate(afcis.load_study(str(study_file))).metrics
    for m in METRICS:
        assert close(by_cli[m], expected[m]), f"{label}: {m} by afcis simulate {by_cli[m]!r} != {expected[m]!r}"
        assert close(by_python[m], expected[m]), f"{label}: {m} by Python {by_python[m]!r} != {expected[m]!r}"


@pytest.mark.parametrize("seed", [11, 12, 13])
def test_tune_writes_studies_that_reproduce_its_rows(cli, tmp_path, seed):
    rng = random.Random(seed)
    closed_loop = seed == 12
    text, car = base_text(rng, f"written_tune_{seed}", "tune", closed_loop)
    payload = car["sprung_mass"] * rng.choice([1.2, 1.35, 1.5])
    text += f"""
[objective]
weights = {{ rms_body_acc = 1.0, max_susp_defl = 0.5 }}

[[objective.scenarios]]
name = "nominal"

[[objective.scenarios]]
name = "payload"
"vehicle.sprung_mass" = {payload}

[[constraints]]
metric = "max_susp_defl"
max = 0.05

[tune]
algorithm = "LN_COBYLA"
max_evals = 20
starts = 2
seed = {seed}
""" + VARIABLES
    study = tmp_path / "tune.toml"
    study.write_text(text)
    run = tmp_path / "run"
    cli("run", study, "--out", run, "--results", tmp_path / "results", "--quiet", "--jobs", "2")
    summary = read_json(run / "summary.json")

    assert_reproduces(cli, run / "tuned.toml", summary["tuned_metrics"], tmp_path / "sim_tuned", "tuned.toml")
    for s in summary["scenarios"]:
        for label in ("initial", "tuned"):
            assert_reproduces(cli, run / s[f"{label}_study"], s[label], tmp_path / f"sim_{s['name']}_{label}",
                              f"{s['name']} {label}")
    # The payload scenario runs the nominal design: M' is the base car's mass.
    payload_study = afcis.load_study(str(run / summary["scenarios"][1]["tuned_study"]))
    assert payload_study.resolved()["controller"]["mass_estimate"] == car["sprung_mass"]
    assert payload_study.resolved()["vehicle"]["sprung_mass"] == payload

    # Each scenario's term, recomputed from its metrics and its passive baseline
    # (weights 1 and 0.5 above); their mean is the best J; the largest binds.
    terms = {}
    for s in summary["scenarios"]:
        t, p = s["tuned"], s["passive"]
        terms[s["name"]] = t["rms_body_acc"] / p["rms_body_acc"] + 0.5 * t["max_susp_defl"] / p["max_susp_defl"]
        assert math.isclose(s["objective"], terms[s["name"]], rel_tol=1e-12)
    assert math.isclose(sum(terms.values()) / len(terms), summary["best"]["objective"], rel_tol=1e-12)
    assert summary["binding_scenario"] == max(terms, key=terms.get)

    # The best history row is the reported tuned result.
    header, rows = read_csv(run / "history.csv")
    best = summary["best"]
    row = next(dict(zip(header, r)) for r in rows if int(r[1]) == best["start"] and int(r[2]) == best["index"])
    assert close(float(row["objective"]), best["objective"])
    for s in summary["scenarios"]:
        for m in ("rms_body_acc", "max_susp_defl"):
            assert close(float(row[f"{s['name']}.{m}"]), s["tuned"][m]), (s["name"], m)


@pytest.mark.parametrize("seed", [21, 22])
def test_pareto_front_and_knee_studies_reproduce_their_rows(cli, tmp_path, seed):
    rng = random.Random(seed)
    text, _ = base_text(rng, f"written_pareto_{seed}", "pareto", closed_loop=seed == 22, unilateral=True)
    text += """
[pareto]
objectives = ["rms_body_acc", "max_susp_defl"]
method = "epsilon"
points = 4

[tune]
algorithm = "LN_COBYLA"
max_evals = 15
""" + VARIABLES
    study = tmp_path / "pareto.toml"
    study.write_text(text)
    run = tmp_path / "run"
    cli("run", study, "--out", run, "--results", tmp_path / "results", "--quiet", "--jobs", "2")
    header, rows = read_csv(run / "front.csv")
    assert rows, "an empty front"
    for r in rows[:: max(1, len(rows) // 4)]:
        row = dict(zip(header, r))
        expected = {m: float(row[m]) for m in METRICS}
        point = int(row["point"])
        assert_reproduces(cli, run / "front" / f"{point:03d}.toml", expected, tmp_path / f"sim_{point}",
                          f"front point {point}")
    knee = read_json(run / "summary.json")["knee"]
    if knee:
        assert_reproduces(cli, run / "knee.toml", knee["metrics"], tmp_path / "sim_knee", "knee.toml")


def test_sweep_point_and_simulate_many_equal_simulate_at_the_point(cli, tmp_path):
    rng = random.Random(31)
    text, _ = base_text(rng, "written_sweep", "sweep", closed_loop=False)
    sweep = text + """
[sweep]
method = "random"
samples = 6
seed = 4

[[sweep.variables]]
path = "controller.kp"
lower = 8000.0
upper = 50000.0

[[sweep.variables]]
path = "controller.kd"
lower = 300.0
upper = 2500.0
"""
    (tmp_path / "sweep.toml").write_text(sweep)
    run = tmp_path / "run"
    cli("run", tmp_path / "sweep.toml", "--out", run, "--results", tmp_path / "results", "--quiet")
    header, rows = read_csv(run / "points.csv")
    simulate_text = text.replace('kind = "sweep"', 'kind = "simulate"')
    kp = [float(dict(zip(header, r))["controller.kp"]) for r in rows]
    kd = [float(dict(zip(header, r))["controller.kd"]) for r in rows]
    many = afcis.simulate_many(afcis.load_study(sweep), {"controller.kp": kp, "controller.kd": kd})
    for i, r in enumerate(rows):
        row = dict(zip(header, r))
        one = afcis.simulate(afcis.load_study(simulate_text, {"controller.kp": kp[i], "controller.kd": kd[i]}))
        for m in METRICS:
            assert close(float(row[m]), one.metrics[m]), (i, m, "points.csv")
            assert close(float(many[m][i]), one.metrics[m]), (i, m, "simulate_many")
