"""Every case of the bad-input catalogue (tests/bad_input_test.cc, where the
CLI must exit 2) raises afcis.StudyError, a ValueError, with exactly the
message `afcis run` prints after "afcis: error: ". The cases are the C++
catalogue's, one for one (the last test checks the two lists match)."""
import pathlib
import re

import pytest

import afcis
from conftest import SOURCE_DIR, run_cli

HEAD = '[study]\nname = "hostile"\n'
CSV_ROAD = '[road]\ntype = "csv"\npath = "road.csv"\n'
TUNE = '[study]\nname = "hostile"\nkind = "tune"\n[tune]\nalgorithm = "LN_BOBYQA"\nmax_evals = 5\n'
SWEEP = '[study]\nname = "hostile"\nkind = "sweep"\n[sweep]\nmethod = "grid"\n'
FREQUENCY = '[study]\nname = "hostile"\nkind = "frequency"\n'
AFC_VARIANT = '[[variants]]\nname = "AFC"\n"controller.type" = "pd_afc"\n'
KP_1_5 = '[[tune.variables]]\npath = "controller.kp"\nlower = 1.0\nupper = 5.0\n'


FIT_HEAD = '[study]\nname = "hostile"\nkind = "fit"\n[fit]\ntraces = ["t.csv"]\nparameters = ["beta"]\n'
TRACE_HEADER = ("time_s,road_m,body_disp_m,body_vel_mps,wheel_disp_m,wheel_vel_mps,pressure_pa,spool_m,"
                "body_acc_mps2,force_n,current_a,reference_m,susp_defl_m,tyre_defl_m\n")
SCENARIO = '[[objective.scenarios]]\nname = "rough"\n"road.type" = "step"\n'

# Cases about options of the command line that the Python API does not have
# (--seed, --max-memory): the C++ test covers them; listed so the lists match.
CLI_ONLY = {"seed negative", "seed beyond 64 bits", "sweep too large for memory", "max-memory in hex",
            "max-memory beyond 64 bits", "sine dwell too large for memory"}


def trace_row(time, cell):
    return time + "," + cell + ",0" * 12 + "\n"


def long_line():
    return "time_s,road_m\n0," + "1" * 1100000 + "\n1,0\n"


# (name, study, extra files, overrides, out): out None = DIR/out; "{dir}" = the case's folder
CATALOGUE = [
    ("wrong type", HEAD + '[controller]\nkp = "stiff"\n', {}, [], None),
    ("negative mass", HEAD + "[vehicle]\nsprung_mass = -290.0\n", {}, [], None),
    ("zero wheel mass", HEAD + "[vehicle]\nunsprung_mass = 0.0\n", {}, [], None),
    ("zero spring", HEAD + "[vehicle]\nspring_stiffness = 0\n", {}, [], None),
    ("negative tyre", HEAD + "[vehicle]\ntyre_stiffness = -1.0\n", {}, [], None),
    ("zero rate", HEAD + "[controller]\nrate = 0.0\n", {}, [], None),
    ("negative rate", HEAD + "[controller]\nrate = -5.0\n", {}, [], None),
    ("zero duration", HEAD + "[simulation]\nduration = 0.0\n", {}, [], None),
    ("negative duration", HEAD + "[simulation]\nduration = -1.0\n", {}, [], None),
    ("NaN", HEAD + "[controller]\nkp = nan\n", {}, [], None),
    ("Inf", HEAD + "[controller]\nkd = inf\n", {}, [], None),
    ("negative Inf", HEAD + "[actuator]\nalpha = -inf\n", {}, [], None),
    ("shaper damping 1", HEAD + '[shaper]\ntype = "zv"\ndamping = 1.0\n', {}, [], None),
    ("shaper damping above 1", HEAD + '[shaper]\ntype = "zv"\ndamping = 1.5\n', {}, [], None),
    ("frequency above Nyquist", HEAD + '[shaper]\ntype = "zv"\nfrequency = 600.0\n', {}, [], None),
    ("substeps zero", HEAD + "[simulation]\nsubsteps = 0\n", {}, [], None),
    ("substeps not integer", HEAD + "[simulation]\nsubsteps = 2.5\n", {}, [], None),
    ("trace too large", HEAD + "[simulation]\nduration = 100000.0\n", {}, [], None),
    ("unknown key", HEAD + "[controller]\nkq = 5.0\n", {}, [], None),
    ("unknown section", HEAD + "[controler]\nkp = 5.0\n", {}, [], None),
    ("duplicate key", HEAD + "[controller]\nkp = 1.0\nkp = 2.0\n", {}, [], None),
    ("malformed TOML", HEAD + "[controller\nkp = 1.0\n", {}, [], None),
    ("set on a missing key", HEAD, {}, ["controller.nope=1"], None),
    ("set without equals", HEAD, {}, ["controller.kp"], None),
    ("set out of range", HEAD, {}, ["controller.rate=-1"], None),
    ("set with invalid UTF-8", HEAD, {}, [b'road.type="iso8\xcf0vch'], None),
    ("unknown shaper", HEAD + '[shaper]\ntype = "zzv"\n', {}, [], None),
    ("zvdn order zero", HEAD + '[shaper]\ntype = "zvdn"\norder = 0\n', {}, [], None),
    ("ei tolerance 1", HEAD + '[shaper]\ntype = "ei"\ntolerance = 1.0\n', {}, [], None),
    ("unknown road", HEAD + '[road]\ntype = "cobbles"\n', {}, [], None),
    ("road key for another type", HEAD + '[road]\ntype = "bump"\namplitude = 0.01\n', {}, [], None),
    ("road class", HEAD + '[road]\ntype = "iso8608"\nclass = "Z"\n', {}, [], None),
    ("unknown integrator", HEAD + '[simulation]\nintegrator = "euler"\n', {}, [], None),
    ("unknown contact", HEAD + '[vehicle]\ntyre_contact = "sticky"\n', {}, [], None),
    ("PSD band above Nyquist", HEAD + "[controller]\nrate = 100.0\n[metrics]\npsd_band_high = 80.0\n", {}, [], None),
    ("name with ../", '[study]\nname = "../escape"\n', {}, [], None),
    ("name with slash", '[study]\nname = "a/b"\n', {}, [], None),
    ("csv road missing", HEAD + CSV_ROAD, {}, [], None),
    ("csv non-increasing time", HEAD + CSV_ROAD, {"road.csv": "time_s,road_m\n0,0\n0.2,0.01\n0.1,0\n"}, [], None),
    ("csv empty cell", HEAD + CSV_ROAD, {"road.csv": "time_s,road_m\n0,0\n0.1,\n0.2,0\n"}, [], None),
    ("csv BOM", HEAD + CSV_ROAD, {"road.csv": "\ufefftime_s,road_m\n0,0\n1,0\n"}, [], None),
    ("csv NaN cell", HEAD + CSV_ROAD, {"road.csv": "time_s,road_m\n0,0\n0.1,nan\n0.2,0\n"}, [], None),
    ("csv one row", HEAD + CSV_ROAD, {"road.csv": "time_s,road_m\n0,0\n"}, [], None),
    ("csv line over 1 MB", HEAD + CSV_ROAD, {"road.csv": long_line()}, [], None),
    ("csv missing column", HEAD + CSV_ROAD, {"road.csv": "t,z\n0,0\n1,0\n"}, [], None),
    ("tune path missing", TUNE + '[[tune.variables]]\npath = "controller.nope"\nlower = 0.0\nupper = 1.0\n', {}, [], None),
    ("tune lower above upper", TUNE + '[[tune.variables]]\npath = "controller.kp"\nlower = 5.0\nupper = 1.0\n', {}, [], None),
    ("unknown NLopt algorithm", TUNE + KP_1_5, {}, ["tune.algorithm=LN_NOPE"], None),
    ("tune max_evals zero", TUNE + KP_1_5, {}, ["tune.max_evals=0"], None),
    ("tune log scale from 0", TUNE + '[[tune.variables]]\npath = "controller.kp"\nlower = 0.0\nupper = 5.0\nscale = "log"\n', {}, [], None),
    ("tune bound outside key range", TUNE + '[[tune.variables]]\npath = "controller.rate"\nlower = -1.0\nupper = 5.0\n', {}, [], None),
    ("constraint metric unknown", TUNE + KP_1_5 + '[[constraints]]\nmetric = "comfort"\nmax = 1.0\n', {}, [], None),
    ("objective weight negative", TUNE + KP_1_5 + "[objective]\nweights = { vdv = -1.0 }\n", {}, [], None),
    ("tune integer key", TUNE + '[[tune.variables]]\npath = "simulation.substeps"\nlower = 1.0\nupper = 4.0\n', {}, [], None),
    ("sweep integer key as a range", SWEEP + '[[sweep.variables]]\npath = "shaper.order"\nlower = 1.0\nupper = 4.0\n', {}, [], None),
    ("tune variable twice", TUNE + '[[tune.variables]]\npath = "controller.kp"\nlower = 1.0\nupper = 50000.0\n'
     '[[tune.variables]]\npath = "controller.kp"\nlower = 2.0\nupper = 30000.0\n', {}, [], None),
    ("sweep variable twice", SWEEP + '[[sweep.variables]]\npath = "controller.kp"\nlower = 1.0\nupper = 5.0\n'
     '[[sweep.variables]]\npath = "controller.kp"\nvalues = [1.0]\n', {}, [], None),
    ("sweep metric twice", SWEEP + 'metrics = ["vdv", "rms_body_acc", "vdv"]\n[[sweep.variables]]\npath = "controller.kp"\nlower = 1.0\nupper = 5.0\n', {}, [], None),
    ("sweep path missing", SWEEP + '[[sweep.variables]]\npath = "shaper.nope"\nlower = 0.0\nupper = 1.0\n', {}, [], None),
    ("sweep grid count zero", SWEEP + '[[sweep.variables]]\npath = "controller.kp"\nlower = 1.0\nupper = 2.0\ncount = 0\n', {}, [], None),
    ("sweep categorical value", SWEEP + '[[sweep.variables]]\npath = "shaper.type"\nvalues = ["zv", "zvx"]\n', {}, [], None),
    ("compare without variants", '[study]\nname = "hostile"\nkind = "compare"\n', {}, [], None),
    ("variant with bad value", '[study]\nname = "hostile"\nkind = "compare"\n[[variants]]\nname = "x"\n"controller.kp" = -4.0\n', {}, [], None),
    ("frequency method unknown", FREQUENCY + '[frequency]\nmethod = "bode"\n' + AFC_VARIANT, {}, [], None),
    ("frequency above Nyquist", FREQUENCY + "[frequency]\nhigh = 600.0\n" + AFC_VARIANT, {}, [], None),
    ("frequency default above Nyquist", FREQUENCY + "[controller]\nrate = 40.0\n" + AFC_VARIANT, {}, [], None),
    ("frequency low above high", FREQUENCY + "[frequency]\nlow = 40.0\nhigh = 20.0\n" + AFC_VARIANT, {}, [], None),
    ("frequency count one", FREQUENCY + "[frequency]\ncount = 1\n" + AFC_VARIANT, {}, [], None),
    ("frequency amplitude zero", FREQUENCY + "[frequency]\namplitude = 0.0\n" + AFC_VARIANT, {}, [], None),
    ("frequency settle negative", FREQUENCY + "[frequency]\nsettle = -1.0\n" + AFC_VARIANT, {}, [], None),
    ("frequency unknown key", FREQUENCY + "[frequency]\nbands = 3\n" + AFC_VARIANT, {}, [], None),
    ("frequency not a table", "frequency = 3\n" + FREQUENCY + AFC_VARIANT, {}, [], None),
    ("frequency without variants", FREQUENCY + '[frequency]\nmethod = "sine"\n', {}, [], None),
    ("frequency variant named passive", FREQUENCY + '[[variants]]\nname = "passive"\n', {}, [], None),
    ("frequency set override", FREQUENCY + AFC_VARIANT, {}, ["frequency.method=nyquist"], None),
    ("shaper design unknown", HEAD + '[shaper]\ntype = "zv"\ndesign = "open_loop"\n', {}, [], None),
    ("shaper design without body mode", HEAD + '[controller]\nkd = 1e6\n[shaper]\ntype = "zv"\ndesign = "closed_loop"\n', {}, [], None),
    ("50 000-part dotted key", HEAD + "a." * 50000 + "a = 1\n", {}, [], None),
    ("50 000-part table name", HEAD + "[" + "t." * 50000 + "t]\n", {}, [], None),
    ("arrays nested 100 000 deep", HEAD + "x = " + "[" * 100000 + "\n", {}, [], None),
    ("inline tables nested deep", HEAD + "x = " + "{a = " * 1000 + "\n", {}, [], None),
    ("deep value in --set", HEAD, {}, ["tune.x=" + "[" * 5000], None),
    ("line over 1 MiB", HEAD + "# " + "x" * 1100000 + "\n", {}, [], None),
    ("seed negative", HEAD, {}, [], None),
    ("seed beyond 64 bits", HEAD, {}, [], None),
    ("fit trace with a NaN cell", FIT_HEAD, {"t.csv": TRACE_HEADER + trace_row("0", "0") + trace_row("0.001", "nan") + trace_row("0.002", "0")}, [], None),
    ("fit trace missing", FIT_HEAD, {}, [], None),
    ("compare baseline unknown", '[study]\nname = "hostile"\nkind = "compare"\n[compare]\nbaseline = "AFCIS"\n' + AFC_VARIANT, {}, [], None),
    ("section another kind reads", SWEEP + KP_1_5.replace("tune", "sweep") + "[tune]\nmax_evals = 30\n", {}, [], None),
    ("set into a section the kind ignores", HEAD, {}, ["tune.max_evals=30"], None),
    ("sweep over scenarios", SWEEP + KP_1_5.replace("tune", "sweep") + "[objective]\n" + SCENARIO, {}, [], None),
    ("scenario with an unknown key", TUNE + KP_1_5 + '[[objective.scenarios]]\nname = "x"\n"road.heigth" = 0.1\n', {}, [], None),
    ("sweep too large for memory", HEAD, {}, [], None),
    ("max-memory in hex", HEAD, {}, [], None),
    ("max-memory beyond 64 bits", HEAD, {}, [], None),
    ("sine dwell too large for memory", HEAD, {}, [], None),
    ("NUL in a key", HEAD + '[controller]\n"k\\u0000p" = 1.0\n', {}, [], None),
    ("NUL in a path", HEAD + '[road]\ntype = "csv"\npath = "road.csv\\u0000/etc/shadow"\n', {"road.csv": "time_s,road_m\n0,0\n1,0\n"}, [], None),
    ("escape sequence in the description", '[study]\nname = "hostile"\ndescription = "\\u001b[31mred"\n', {}, [], None),
    ("unwritable output", HEAD, {}, [], "/proc/afcis_cannot"),
    ("output is a file", HEAD, {"a_file": "x"}, [], "{dir}/a_file"),
]


def as_bytes(text):
    return text if isinstance(text, bytes) else text.encode("utf-8")


@pytest.mark.parametrize("name,study,files,overrides,out", CATALOGUE, ids=[c[0] for c in CATALOGUE])
def test_bad_input_raises_study_error_with_the_cli_message(tmp_path, name, study, files, overrides, out):
    if name in CLI_ONLY:
        pytest.skip("a command-line option the Python API does not have (tests/bad_input_test.cc)")
    (tmp_path / "study.toml").write_text(study)
    for file_name, text in files.items():
        (tmp_path / file_name).write_bytes(text.encode("utf-8"))
    out_dir = str(tmp_path / "out") if out is None else out.replace("{dir}", str(tmp_path))
    args = [b"run", as_bytes(str(tmp_path / "study.toml")), b"--results", as_bytes(str(tmp_path / "results")),
            b"--out", as_bytes(out_dir)]
    if overrides:
        args += [b"--set", *map(as_bytes, overrides)]
    proc = run_cli(*[a.decode("utf-8", "surrogateescape") for a in args], check=False)
    assert proc.returncode == 2, proc.stderr
    stderr = proc.stderr.decode("utf-8", "surrogateescape")
    assert stderr.startswith("afcis: error: ") and stderr.endswith("\n") and stderr.count("\n") == 1, stderr
    cli_message = stderr[len("afcis: error: "):-1]
    with pytest.raises(afcis.StudyError) as caught:
        s = afcis.load_study(tmp_path / "study.toml", overrides)
        afcis.run(s, out=out_dir, results=tmp_path / "py_results")
    assert isinstance(caught.value, ValueError)
    # the CLI's --results folder differs from ours only where a message names it (none of the catalogue's)
    assert str(caught.value) == cli_message
    assert not (pathlib.Path(out_dir) / "summary.json").exists()


def test_the_catalogue_is_the_cli_tests_catalogue():
    text = (SOURCE_DIR / "tests" / "bad_input_test.cc").read_text()
    body = text[text.index("std::vector<BadInput> Catalogue()"):text.index("std::string RunCommand")]
    cxx_names = re.findall(r'^\s+\{"([^"]+)",', body, flags=re.M)
    assert cxx_names == [c[0] for c in CATALOGUE]


# Hostile Python values (the third review): each raises a Python exception, none
# crashes the interpreter. Run in a child interpreter, so that a crash is a
# failed case with its name, not the end of the test session.
HOSTILE_PYTHON = {
    "self-containing list as an override":
        "l = []\nl.append(l)\nafcis.load_study(HEAD, {'controller.kp': l})",
    "list nested 100000 deep as an override":
        "v = 1.0\nfor _ in range(100000): v = [v]\nafcis.load_study(HEAD, {'controller.kp': v})",
    "Study.__new__ name": "afcis.Study.__new__(afcis.Study).name",
    "simulate of Study.__new__": "afcis.simulate(afcis.Study.__new__(afcis.Study))",
    "Objective.__new__ call": "afcis.Objective.__new__(afcis.Objective)([1.0])",
    "Result.__new__ rows": "afcis.Result.__new__(afcis.Result).rows",
    "NUL in a study path": "afcis.load_study(STUDY + '\\0/etc/passwd')",
    "seed beyond 2^53": "afcis.run(afcis.load_study(HEAD), out=OUT, results=OUT + '_r', seed=2**60)",
    "hex text as a number": "afcis.simulate_many(afcis.load_study(HEAD), {'controller.kp': ['0x10']})",
    "masked array": ("import numpy\nafcis.simulate_many(afcis.load_study(HEAD), "
                     "{'controller.kp': numpy.ma.masked_array([1e4, 2e4], mask=[False, True])})"),
    "complex values": "afcis.simulate_many(afcis.load_study(HEAD), {'controller.kp': [1e4 + 5e3j, 2e4]})",
}


@pytest.mark.parametrize("name", list(HOSTILE_PYTHON), ids=list(HOSTILE_PYTHON))
def test_hostile_python_values_raise_and_crash_nothing(tmp_path, name):
    import subprocess
    import sys
    (tmp_path / "study.toml").write_text(HEAD)
    script = ("import afcis, sys\nHEAD = " + repr(HEAD) + "\nSTUDY = " + repr(str(tmp_path / "study.toml")) +
              "\nOUT = " + repr(str(tmp_path / "out")) + "\ntry:\n" +
              "".join("    " + line + "\n" for line in HOSTILE_PYTHON[name].splitlines()) +
              "except (TypeError, ValueError) as e:\n    print(type(e).__name__, e)\n    sys.exit(0)\n"
              "print('no exception')\nsys.exit(3)\n")
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"{name}: exit {proc.returncode}: {proc.stdout} {proc.stderr}"
    assert not (tmp_path / "out" / "summary.json").exists()
