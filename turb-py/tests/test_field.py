"""turb.field: bit for bit the command line's `turb field`; its two-point correlations
against the isotropic closed forms evaluated with SciPy's Bessel functions; refusals."""

import math

import numpy as np
import pytest
from scipy import integrate, special

import turb

QUAD = {"fr": (3.0, 3.0, 0.0), "rl": (-3.0, -3.0, 0.0), "fl": (3.0, -3.0, 0.0), "rr": (-3.0, 3.0, 0.0)}
OPTS = dict(airspeed=40.0, span=10.0, dt=0.02, duration=40.0, altitude=100.0, w20=25.0, seed=3)


def test_field_equals_the_command_line(tmp_path, turb_cli):
    points = tmp_path / "quad.csv"
    points.write_text("name,x,y,z\n" + "".join(f"{n},{x},{y},{z}\n" for n, (x, y, z) in QUAD.items()))
    out = tmp_path / "f.csv"
    turb_cli("field", "--points", points, "--model", "von-karman", "--altitude", 100, "--w20", 25,
             "--airspeed", 40, "--span", 10, "--dt", 0.02, "--duration", 40, "--seed", 3, "-o", out)
    table = np.genfromtxt(out, delimiter=",", names=True)
    t, v = turb.field(QUAD, "von-karman", **OPTS)
    assert v.shape == (len(t), 4, 3)
    np.testing.assert_array_equal(table["time"], t)
    for a, name in enumerate(QUAD):
        for i, c in enumerate("uvw"):
            np.testing.assert_array_equal(table[f"{c}_{name}"], v[:, a, i])


def vk_f_g(r, a):
    """The von Karman longitudinal and transverse correlations (SciPy's K_nu)."""
    xi = r / a
    c = 2 ** (2 / 3) / special.gamma(1 / 3) * xi ** (1 / 3)
    return c * special.kv(1 / 3, xi), c * (special.kv(1 / 3, xi) - xi / 2 * special.kv(2 / 3, xi))


def test_lateral_correlations_are_the_isotropic_closed_forms():
    # isotropic field sigma 5 ft/s, L 200 ft; points across the flow at 0.25 L and 1 L
    sigma, length, v_air, dt, duration = 5.0, 200.0, 60.0, 0.1, 6000.0
    a = length / (math.sqrt(math.pi) * special.gamma(5 / 6) / special.gamma(1 / 3))
    pts = {"c": (0, 0, 0), "y1": (0, 0.25 * length, 0), "y2": (0, length, 0)}
    t, v = turb.field(pts, "von-karman", airspeed=v_air, span=10.0, dt=dt, duration=duration,
                      sigma=sigma, length=length, seed=8)
    n = len(t)
    # the variance above the Nyquist frequency is not synthesized: at most this fraction
    k_n = math.pi / (dt * v_air)
    phi_u = lambda k: (2 * length / math.pi) / (1 + (a * k) ** 2) ** (5 / 6)  # per sigma^2
    tail = integrate.quad(phi_u, k_n, np.inf, limit=200)[0]
    # standard error of a sample covariance: (2 pi / T) int 2 S^2 dw over all w (two-sided)
    phi_t = lambda w: phi_u(w / v_air) / v_air * sigma**2 / 2
    se = math.sqrt(2 * math.pi / (n * dt) * 2 * 2 * integrate.quad(lambda w: phi_t(w) ** 2, 0, np.inf, limit=200)[0])
    for b, r in ((1, 0.25 * length), (2, length)):
        f, g = vk_f_g(r, a)
        for i, expected in ((0, g), (1, f), (2, g)):  # u and w across the separation, v along it
            sample = np.mean(v[:, 0, i] * v[:, b, i])
            assert abs(sample - sigma**2 * expected) < 5 * se + tail * sigma**2, (i, r, sample, expected)


def test_points_draw_their_own_noise_and_the_seed_decides():
    far = {"a": (0, 0, 0), "b": (0, 1e6, 0)}
    _, v1 = turb.field(far, "dryden", **OPTS)
    _, v2 = turb.field(far, "dryden", **OPTS)
    np.testing.assert_array_equal(v1, v2)
    _, v3 = turb.field(far, "dryden", **{**OPTS, "seed": 4})
    assert not np.array_equal(v1, v3)
    _, v4 = turb.field(far, "dryden", realization=1, **OPTS)
    assert not np.array_equal(v1, v4)


@pytest.mark.parametrize(
    "points, message",
    [
        ({}, "points must be at least one point, got none"),
        ([("a", 0, 0, 0), ("a", 1, 0, 0)], "points[1].name 'a' appears twice (first at points[0])"),
        ([("a", 0, float("nan"), 0)], "points[0].y must be finite, got NaN"),
        ([("a b", 0, 0, 0)], "points[0].name must be non-empty, of letters, digits, _ - ., got a b"),
        ([("a", 0, 0, 0), ("b", 0, 1e200, 0)], "points[1].y must be at most 1e9 in magnitude, got 1e200"),
    ],
)
def test_bad_points_raise_value_error_naming_them(points, message):
    with pytest.raises(ValueError) as e:
        turb.field(points, "dryden", **OPTS)
    assert str(e.value) == message


def test_bad_options_and_the_memory_cap():
    with pytest.raises(ValueError, match="^airspeed must be finite and > 0, got 0"):
        turb.field(QUAD, "dryden", **{**OPTS, "airspeed": 0.0})
    with pytest.raises(ValueError, match="^coherence 'kaimal' is not one of isotropic, iec, davenport"):
        turb.field(QUAD, "dryden", coherence="kaimal", **OPTS)
    with pytest.raises(TypeError, match="points\\[0\\]"):
        turb.field([("a", 0, 0)], "dryden", **OPTS)
    many = {f"p{k}": (0.0, float(k), 0.0) for k in range(3000)}
    turb.set_max_memory("64MB")
    try:
        with pytest.raises(ValueError, match="3000 points at block"):
            turb.field(many, "dryden", **OPTS)
    finally:
        turb.set_max_memory(None)


ROTOR = dict(rotor_radius=20.0, blades=3, rpm=300.0, stations=[0.5, 1.0])


def test_modal_field_equals_the_command_line(tmp_path, turb_cli):
    points = tmp_path / "hubs.csv"
    points.write_text("name,x,y,z\nfr,8,8,0\nrl,-8,-8,-1\n")
    opts = dict(sigma=1.0, length=40.0, airspeed=0.0, span=10.0, dt=0.01, duration=2.0, seed=5,
                sweep_velocity=2.0, modes=64)
    cli = ["--model", "von-karman", "--sigma", 1, "--length", 40, "--airspeed", 0, "--span", 10,
           "--dt", 0.01, "--duration", 2, "--seed", 5, "--sweep-velocity", 2, "--modes", 64]
    rotor_cli = ["--rotor-radius", 20, "--blades", 3, "--rpm", 300, "--stations", "0.5,1"]
    cases = [
        (rotor_cli, dict(ROTOR), ["b0_s0", "b0_s1", "b1_s0", "b1_s1", "b2_s0", "b2_s1"]),
        (["--points", points, *rotor_cli], dict(ROTOR, points={"fr": (8, 8, 0), "rl": (-8, -8, -1)}),
         [f"{h}_b{k}_s{j}" for h in ("fr", "rl") for k in range(3) for j in range(2)]),
        (["--points", points], dict(points=[("fr", 8, 8, 0), ("rl", -8, -8, -1)]), ["fr", "rl"]),
    ]
    for extra, kwargs, names in cases:
        out = tmp_path / "m.csv"
        turb_cli("field", *cli, *extra, "-o", out)
        table = np.genfromtxt(out, delimiter=",", names=True)
        t, got_names, v = turb.modal_field("von-karman", **opts, **kwargs)
        assert got_names == names
        assert v.shape == (len(t), len(names), 3)
        np.testing.assert_array_equal(table["time"], t)
        for a, name in enumerate(names):
            for i, c in enumerate("uvw"):
                np.testing.assert_array_equal(table[f"{c}_{name}"], v[:, a, i])


def test_a_blade_tip_in_hover_has_the_rotational_sampling_autocorrelation():
    # frozen field, V = 0: the tip at radius r sees sigma^2 g(2 r |sin(Omega tau / 2)|) at lag
    # tau, g from SciPy's Bessel functions; 200 realizations of two revolutions of 40 samples
    from scipy import stats

    sigma, length, r, rpm = 1.0, 40.0, 20.0, 300.0
    a = length / (math.gamma(0.5) * math.gamma(5 / 6) / math.gamma(1 / 3))
    dt, lags = 0.2 / 40, [5, 10, 20]
    reals = 200
    est = np.empty((reals, len(lags)))
    for k in range(reals):
        _, _, v = turb.modal_field("von-karman", sigma=sigma, length=length, airspeed=0.0, span=10.0,
                                   dt=dt, duration=0.4, rotor_radius=r, blades=1, rpm=rpm,
                                   stations=[1.0], seed=8, realization=k)
        w = v[:, 0, 2]
        est[k] = [np.mean(w[:-lag] * w[lag:]) for lag in lags]
    omega = 2 * math.pi * rpm / 60
    bound = stats.t.isf(1e-3 / (2 * len(lags)), reals - 1)
    for i, lag in enumerate(lags):
        d = 2 * r * abs(math.sin(omega * lag * dt / 2))
        oracle = sigma**2 * vk_f_g(d, a)[1]
        mean, se = est[:, i].mean(), est[:, i].std(ddof=1) / math.sqrt(reals)
        assert abs(mean - oracle) < bound * se, (lag, mean, se, oracle)


def test_modal_field_refusals_name_the_parameter():
    base = dict(sigma=1.0, length=40.0, airspeed=0.0, span=10.0, dt=0.01, duration=1.0)
    with pytest.raises(TypeError, match="rotor_radius needs blades, rpm"):
        turb.modal_field("dryden", **base, rotor_radius=10.0, stations=[1.0])
    with pytest.raises(TypeError, match="need rotor_radius"):
        turb.modal_field("dryden", **base, points={"a": (0, 0, 0)}, blades=3)
    with pytest.raises(ValueError, match=r"stations\[1\] must be a fraction"):
        turb.modal_field("dryden", **base, **dict(ROTOR, stations=[0.5, 2.0]))
    with pytest.raises(ValueError, match="airspeed must be > 0, or a sweep_velocity"):
        turb.modal_field("dryden", **base, points={"a": (0, 0, 0)})
    with pytest.raises(ValueError, match="points must be points or a rotor"):
        turb.modal_field("dryden", **base)
    with pytest.raises(ValueError, match="modes must be an integer"):
        turb.modal_field("dryden", **base, points={"a": (0, 0, 0)}, modes=-1)
