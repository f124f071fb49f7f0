"""The Python module against the thesis tables, and against the ringtire command: the same
numbers, bitwise, and the same error texts. Run by ctest (python/tests/CMakeLists.txt) with
PYTHONPATH = the build tree's python/ folder and RINGTIRE_EXE = the built executable."""

import csv
import math
import os
import pathlib
import pickle
import subprocess

import numpy as np
import pytest

import ringtire

THESIS = pathlib.Path(__file__).resolve().parents[2] / "tests" / "data" / "thesis"
EXE = os.environ.get("RINGTIRE_EXE", "ringtire")

# Table 3.2 is printed with two decimals; Table 8.3 with four significant digits
# (the tolerances of tests/modes_test.cc and tests/estimate_test.cc).
TABLE_32_TOL_RAD_S = 0.01
TABLE_83_REL_TOL = 5e-4


def thesis_table(name):
    with open(THESIS / name, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def run_cli(*args, check=True):
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"ringtire {' '.join(map(str, args))} failed:\n{r.stderr}")
    return r


def test_modes_reproduce_table_3_2():
    p = ringtire.preset("bohm")
    rows = thesis_table("table_3_2_natural_frequencies.csv")
    assert len(rows) == 15
    for row in rows:
        n, Omega = int(row["n"]), float(row["Omega"])
        pressure = "omitted" if n >= 2 else "follower"  # docs/errata.md, entry 1
        for wheel in ("fixed", "free"):
            low = {f.branch: f.omega_rad_s
                   for f in ringtire.modes(p, n, Omega, wheel=wheel, pressure=pressure)
                   if f.set == "low"}
            assert low["forward"] == pytest.approx(float(row[f"{wheel}_forward"]),
                                                   abs=TABLE_32_TOL_RAD_S)
            assert -low["backward"] == pytest.approx(float(row[f"{wheel}_backward"]),
                                                     abs=TABLE_32_TOL_RAD_S)


def test_estimate_reproduces_table_8_3():
    measured = {int(r["n"]): float(r["fixed_wheel"])
                for r in thesis_table("table_8_1_measured_pirelli.csv") if int(r["n"]) in (0, 5, 6)}
    printed = {r["symbol"]: float(r["value"])
               for r in thesis_table("table_8_2_8_3_pirelli_parameters.csv")}
    e = ringtire.estimate(ringtire.preset("pirelli-heavy"), measured)
    for key in ("EI", "kw", "kv"):
        assert e[key] == pytest.approx(printed[key], rel=TABLE_83_REL_TOL), key


SPEC = """
[base]
preset = "bohm"
set = {{ kw = 8e5 }}
[model]
ring = "{ring}"
Omega = 50
modes = 80
[[axis]]
param = "lambda"
values = [0.03, 0.05]
[frequency]
unit = "Hz"
log = {{ from = 1, to = 300, count = 97 }}
[[quantity]]
kind = "frf"
functions = ["H22", "Hb1", "Hg3"]
"""


@pytest.mark.parametrize("ring", ["inextensible", "extensible"])
def test_frf_is_bitwise_the_hdf5_file_of_ringtire_sweep(tmp_path, ring):
    spec = tmp_path / "s.toml"
    spec.write_text(SPEC.format(ring=ring))
    run_cli("sweep", spec, "--output", tmp_path / "s.h5")
    file = ringtire.read_sweep(tmp_path / "s.h5")
    memory = ringtire.run_sweep(spec)
    for i, lam in enumerate(file["axes"]["lambda"]):
        p = ringtire.params("bohm", kw=8e5, **{"lambda": lam})
        r = ringtire.frf(p, ["H22", "Hb1", "Hg3"], omega_rad_s=file["frequency_rad_s"],
                         Omega_rad_s=50, ring=ring, modes=80)
        for name in ("H22", "Hb1", "Hg3"):
            from_file = file["datasets"][name]["values"][i]
            assert np.array_equal(r[name], from_file), name  # bitwise, not approximately
    for name, d in file["datasets"].items():
        assert np.array_equal(memory["datasets"][name]["values"], d["values"]), name
        assert memory["datasets"][name]["unit"] == d["unit"]


def test_frf_grid_units_and_result():
    p = ringtire.preset("bohm")
    by_hz = ringtire.frf(p, "H22", f_hz=[10.0, 100.0])
    by_rad = ringtire.frf(p, "H22", omega_rad_s=[20 * math.pi, 200 * math.pi])
    assert np.array_equal(by_hz["H22"], by_rad["H22"])
    assert by_hz.units["H22"] == "m/N"
    with pytest.raises(ringtire.InputError, match=r"f_hz = -1 Hz is out of range: allowed \[0, inf\) Hz"):
        ringtire.frf(p, "H22", f_hz=[10.0, -1.0])
    assert by_hz["H22"].dtype == np.complex128
    mob = ringtire.frf(p, "H22", f_hz=[10.0, 100.0], motion="mobility")
    # mobility = j omega x receptance (a limit of the definition, not of the code)
    assert np.allclose(mob["H22"], 1j * by_hz.omega_rad_s * by_hz["H22"], rtol=1e-15, atol=0)


def test_natural_frequencies_are_bitwise_the_sweep_quantity(tmp_path):
    spec = tmp_path / "m.toml"
    spec.write_text('[model]\nOmega = 120\n[[axis]]\nparam = "EA"\nvalues = [3e5, 6e5]\n'
                    '[[quantity]]\nkind = "natural_frequencies"\nn = 3\nring = "extensible"\n'
                    'set = "both"\n')
    run_cli("sweep", spec, "--output", tmp_path / "m.h5")
    d = ringtire.read_sweep(tmp_path / "m.h5")["datasets"]["natural_frequencies"]
    for i, EA in enumerate([3e5, 6e5]):
        p = ringtire.params(EA=EA)
        got = {f"n=3 {f.set} {f.branch}": f.omega_rad_s
               for f in ringtire.modes(p, 3, 120.0, ring="extensible")}
        for j, label in enumerate(d["columns"]):
            assert got[label] == d["values"][i, j], label


def test_contact_is_bitwise_the_sweep_quantity():
    p = ringtire.preset("bohm")
    c = ringtire.contact(p, d0_m=0.02, Omega_rad_s=30.0, modes=60)
    assert c["status"] == "converged"
    s = ringtire.run_sweep('[model]\nOmega = 30\n[[axis]]\nparam = "kw"\nvalues = [7.63e5]\n'
                           '[[quantity]]\nkind = "contact"\nd0 = [0.02]\nmodes = 60\n')
    for dataset, key in [("phi_f", "phi_f_rad"), ("phi_r", "phi_r_rad"), ("Fz", "Fz_N"),
                         ("Fx", "Fx_N"), ("contact_length", "contact_length_m")]:
        d = s["datasets"][dataset]
        assert d["columns"] == ["d0=0.02 m"]
        assert d["values"][0, 0] == c[key], dataset


def test_a_failed_point_says_why_and_a_warning_arrives_as_a_note():
    s = ringtire.run_sweep('[[axis]]\nparam = "tau"\nvalues = [0.0004, 0.01]\n'
                           '[[quantity]]\nkind = "contact"\nFz = [2500, 5e5]\nmodes = 30\n')
    d = s["datasets"]["phi_f"]
    assert list(d["status"]) == [2, 2]  # 5e5 N has no contact solution at either point
    thin = ringtire.contact(ringtire.params("bohm", tau=0.0004), Fz_N=2500.0, modes=30)
    notes = d["notes"][0]
    assert ["warning: " + w for w in thin["warnings"]] == notes[:len(thin["warnings"])]
    assert notes[-1].startswith("failed (")
    assert d["notes"][1][-1].startswith("failed (")


def test_sweep_spec_errors_have_the_text_of_the_command(tmp_path):
    spec = tmp_path / "bad.toml"
    spec.write_text('[model]\nOmega = 2e4\n[[quantity]]\nkind = "natural_frequencies"\n')
    r = run_cli("sweep", spec, "--output", tmp_path / "o.h5", check=False)
    assert r.returncode == 2
    with pytest.raises(ringtire.InputError) as e:
        ringtire.run_sweep(spec)
    assert isinstance(e.value, ValueError)
    assert r.stderr.strip() == f"ringtire sweep: error: {e.value}"


def test_parameter_errors_name_the_parameter_unit_and_range(tmp_path):
    with pytest.raises(ringtire.InputError, match=r"kw.*-1.*N/m\^2"):
        ringtire.params(kw=-1)
    with pytest.raises(ringtire.InputError, match="unknown parameter 'kww'"):
        ringtire.params(kww=1)
    p = ringtire.preset("bohm")
    with pytest.raises(ringtire.InputError, match="kw"):
        p.kw = float("nan")
    f = tmp_path / "t.toml"
    f.write_text('preset = "pirelli-light"\nkw = 1.0e6\nlambda = -3\n')
    with pytest.raises(ringtire.InputError, match=r"t\.toml:3"):
        ringtire.params(file=f)


def test_params_builder_applies_preset_then_file_then_overrides(tmp_path):
    f = tmp_path / "t.toml"
    f.write_text('preset = "pirelli-light"\nkw = 1.0e6\nkv = 3e5\n')
    p = ringtire.params("bohm", file=f, kv=4e5)
    light = ringtire.preset("pirelli-light")
    assert (p.R, p.kw, p.kv) == (light.R, 1.0e6, 4e5)
    assert pickle.loads(pickle.dumps(p)).to_dict() == p.to_dict()
    keys = [i["key"] for i in ringtire.param_info()]
    assert keys[:3] == ["R", "b", "rhoA"] and "lambda" in keys


# bench/numpy_frf.py: the 15 functions written out in NumPy from Eqs. (6.8), (6.11), (7.14)-(7.22),
# a second implementation. Against it: the plain n-series to rounding (the low frequencies lose
# ulps in the rigid-body cancellations of both), and the tail-corrected N = 100 to the 1e-6 of
# each function's maximum that docs/transfer-functions.md states, against N = 2000 without a tail.
NUMPY_SAME_SERIES_TOL = 1e-11
TAIL_ACCURACY_TOL = 1e-6


def numpy_reference():
    import importlib.util
    path = pathlib.Path(__file__).resolve().parents[2] / "bench" / "numpy_frf.py"
    spec = importlib.util.spec_from_file_location("numpy_frf", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def speed_sweep(tmp_path, modes, tail):
    spec = tmp_path / f"n{modes}_{tail}.toml"
    names = ", ".join(f'"{f}"' for f in numpy_reference().FUNCTIONS)
    spec.write_text(f'[base]\npreset = "bohm"\n[model]\nmodes = {modes}\n'
                    f'tail = {"true" if tail else "false"}\n'
                    '[[axis]]\nparam = "Omega"\nlin = { from = 0, to = 200, count = 3 }\n'
                    '[frequency]\nunit = "rad/s"\nlog = { from = 1, to = 3000, count = 60 }\n'
                    f'[[quantity]]\nkind = "frf"\nfunctions = [{names}]\n')
    return ringtire.run_sweep(spec)


def test_the_sweep_equals_an_independent_numpy_implementation(tmp_path):
    ref = numpy_reference()
    plain = speed_sweep(tmp_path, 100, False)
    tailed = speed_sweep(tmp_path, 100, True)
    Omegas = np.asarray(plain["axes"]["Omega"])
    omega = np.asarray(plain["frequency_rad_s"])
    assert Omegas.shape == (3,) and omega.shape == (60,)
    same_n = ref.sweep(Omegas, omega, 100, 8)
    long_sum = ref.sweep(Omegas, omega, 2000, 1)
    for f in ref.FUNCTIONS:
        peak = np.max(np.abs(long_sum[f]))
        err = np.max(np.abs(plain["datasets"][f]["values"] - same_n[f]))
        assert err <= NUMPY_SAME_SERIES_TOL * peak, (f, err / peak)
        err = np.max(np.abs(tailed["datasets"][f]["values"] - long_sum[f]))
        assert err <= TAIL_ACCURACY_TOL * peak, (f, err / peak)
