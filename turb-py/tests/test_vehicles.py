"""Vehicles, CETI and ADE from Python: the numbers of `turb vehicle`, `turb ceti` and
`turb ade`, and the identities that define them."""

import json

import numpy as np
import pytest

import turb

CETI = {"sigma": 3.0, "u0": 15.0, "dt": 0.01, "duration": 20.0, "seed": 4}


def test_vehicle_equals_the_model_file_of_the_command_line(turb_cli, tmp_path):
    out = tmp_path / "uh60.json"
    turb_cli("vehicle", "--preset", "uh60", "--fidelity", "flapping", "-o", out)
    v = turb.vehicle("uh60", fidelity="flapping")
    assert v.to_json() == out.read_text()
    f = turb.vehicle(str(out))
    assert np.array_equal(f.A, v.A) and np.array_equal(f.Bt, v.Bt)
    n = len(v.state_names)
    assert v.A.shape == (n, n) and v.B.shape == (n, 4) and v.Bt.shape == (n, 6)
    assert v.input_names == ["lat", "lon", "ped", "col"] and v.input_units == ["in"] * 4
    assert len(v.state_units) == n and v.gust_units[3:] == ["rad/s"] * 3
    assert n > 9, "the flapping level adds rotor states to the 9 body states"


def test_stabilize_acah_holds_every_mode_below_10_s():
    # numpy's eigenvalues of A - B K: every pole decays, none slower than 10 s, where
    # mirroring leaves the heading integrator at 0
    for name in ["uh60", "nasa-quad", "iris-plus"]:
        v = turb.vehicle(name, fidelity="full")
        closed, k = v.stabilize_acah()
        np.testing.assert_allclose(closed.A, v.A - v.B @ k, rtol=0, atol=1e-12 * np.abs(v.A).max())
        poles = np.linalg.eigvals(closed.A)
        assert np.all(poles.real < -0.1), (name, poles[np.argmax(poles.real)])
        body = [v.state_names.index(s) for s in ["u", "v", "w", "p", "q", "r", "phi", "theta", "psi"]]
        rotor = [i for i in range(len(v.state_names)) if i not in body]
        assert np.all(k[:, rotor] == 0.0), "the law feeds back body states alone"
        assert "attitude hold" in closed.provenance
        mirrored, _ = v.stabilize_mirror()
        assert np.max(np.linalg.eigvals(mirrored.A).real) > -1e-9


def test_stabilize_mirror_closes_the_loop_with_its_gain():
    v = turb.vehicle("uh60")
    closed, k = v.stabilize_mirror()
    assert k.shape == (4, len(v.state_names))
    np.testing.assert_allclose(closed.A, v.A - v.B @ k, rtol=0, atol=1e-12 * np.abs(v.A).max())
    open_poles = np.linalg.eigvals(v.A)
    closed_poles = np.linalg.eigvals(closed.A)
    # the hover phugoid is unstable; the heading integrator (psi' = r) stays at 0
    assert np.any(open_poles.real > 1e-3) and np.all(closed_poles.real < 1e-9)
    # mirroring reflects each unstable pole: the closed-loop spectrum is the open one's with
    # the real parts made non-positive
    np.testing.assert_allclose(
        np.sort_complex(closed_poles),
        np.sort_complex(-np.abs(open_poles.real) + 1j * open_poles.imag),
        rtol=1e-8,
    )
    names = {name for name, _ in v.modes()}
    assert all(isinstance(e, complex) for _, e in v.modes()) and len(names) >= 3


def test_ceti_equals_turb_ceti_bit_for_bit(turb_cli, tmp_path):
    out = tmp_path / "c.npy"
    args = [x for k, val in CETI.items() for x in ("--" + k, val)]
    turb_cli("ceti", *args, "-o", out)
    table = np.load(out)
    t, c, names = turb.ceti("uh60", **CETI)
    assert names == ["lat", "lon", "ped", "col"]
    assert np.array_equal(t, table[:, 0]) and np.array_equal(c, table[:, 1:])


def test_ade_equals_turb_ade_and_its_mapping(turb_cli, tmp_path):
    out, diag = tmp_path / "g.npy", tmp_path / "d.json"
    args = [x for k, val in CETI.items() for x in ("--" + k, val)]
    turb_cli("ade", "--bt", "columns-no-kinematics", *args, "-o", out, "--diagnostics", diag)
    _, c, _ = turb.ceti("uh60", **CETI)
    gusts, d = turb.ade(c, turb.vehicle("uh60"), bt="columns-no-kinematics")
    assert np.array_equal(gusts, np.load(out)[:, 1:])
    assert d == json.loads(diag.read_text()), "the diagnostics of turb ade --diagnostics"
    assert d["bt"] == "columns-no-kinematics" and d["vehicle"] == "uh60"
    m = np.array(d["mapping"])
    assert m.shape == (6, 4)
    np.testing.assert_allclose(gusts, c @ m.T, rtol=1e-12, atol=1e-14)


def test_ade_checks_the_controls():
    v = turb.vehicle("uh60")
    with pytest.raises(ValueError, match="controls has 3 columns for the 4 controls"):
        turb.ade(np.zeros((10, 3)), v)
    with pytest.raises(ValueError, match="the uh60 CETI model needs sigma and u0"):
        turb.ceti("uh60", dt=0.01, duration=1.0)
