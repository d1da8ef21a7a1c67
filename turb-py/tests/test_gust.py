"""turb.gust equals `turb gust -o file.npy` with the same options bit for bit; the stream
equals the record; spectra equal the MIL-F-8785C closed forms."""

import numpy as np
import pytest

import turb

BASE = {"altitude": 100.0, "w20": 30.0, "airspeed": 60.0, "span": 40.0, "dt": 0.01, "duration": 30.0, "seed": 7}


def cli_args(model, method, kw):
    args = ["gust", "--model", model, "--method", method]
    for k, v in kw.items():
        args += ["--" + k.replace("_", "-"), v]
    return args


@pytest.mark.parametrize(
    "model,method,extra",
    [
        ("dryden", "zoh", {}),
        ("dryden", "tustin", {}),
        ("dryden", "recursive", {}),
        ("dryden", "exact", {"units": "m", "airspeed": 18.0, "span": 12.0, "altitude": 30.0, "w20": 9.0}),
        ("von-karman", "zoh", {}),
        ("von-karman", "exact", {"signs": "+q+r"}),
        ("von-karman", "sinusoids", {"terms": 64}),
        ("von-karman", "fft", {}),
        ("dryden", "zoh", {"altitude": 3000.0, "w20": None, "severity": "moderate"}),
    ],
)
def test_gust_equals_the_command_line_bit_for_bit(turb_cli, tmp_path, model, method, extra):
    kw = {k: v for k, v in {**BASE, **extra}.items() if v is not None}
    out = tmp_path / "g.npy"
    turb_cli(*cli_args(model, method, kw), "-o", out)
    table = np.load(out)
    t, g, names = turb.gust(model, method=method, **kw)
    assert names == ["u", "v", "w", "p", "q", "r"]
    assert g.shape == (table.shape[0], 6) and g.dtype == np.float64
    assert np.array_equal(t, table[:, 0])
    assert np.array_equal(g, table[:, 1:]), "the Python record differs from turb gust's"


def test_stream_equals_record():
    t, g, _ = turb.gust("von-karman", method="exact", **BASE)
    opts = {k: v for k, v in BASE.items() if k != "duration"}
    gen = turb.GustGenerator("von-karman", method="exact", **opts)
    first = gen.step()
    block = gen.fill(len(t) - 1)
    assert np.array_equal(first, g[0]) and np.array_equal(block, g[1:])


def test_realizations_are_distinct_streams():
    _, g0, _ = turb.gust("dryden", realization=0, **BASE)
    _, g1, _ = turb.gust("dryden", realization=1, **BASE)
    assert not np.array_equal(g0, g1)
    assert np.array_equal(g1, turb.gust("dryden", realization=1, **BASE)[1])


def test_dryden_spectrum_is_the_closed_form():
    # MIL-F-8785C: Phi_u(w) = sigma_u^2 (2 L_u / (pi V)) / (1 + (L_u w / V)^2)
    v = 60.0
    t = turb.turbulence("dryden", altitude=100.0, w20=30.0, airspeed=v, span=40.0)
    (su, _, _), (lu, _, _) = t.sigma, t.length
    w = np.logspace(-2, 2, 25)
    closed = su**2 * (2 * lu / (np.pi * v)) / (1 + (lu * w / v) ** 2)
    psd = turb.spectrum("u", w, "dryden", altitude=100.0, w20=30.0, airspeed=v, span=40.0)
    np.testing.assert_allclose(psd, closed, rtol=1e-12)


def test_spectrum_integrates_to_the_variance():
    # one-sided in omega: integral_0^inf Phi_u d omega = sigma_u^2 (Dryden u: the tail beyond
    # 1e4 rad/s carries sigma^2 (2 / pi) V / (L w) ~ 1e-5 of it; trapezoid on 20001 log points)
    t = turb.turbulence("dryden", altitude=100.0, w20=30.0, airspeed=60.0, span=40.0)
    w = np.logspace(-5, 4, 20001)
    psd = turb.spectrum("u", w, "dryden", altitude=100.0, w20=30.0, airspeed=60.0, span=40.0)
    area = np.sum(0.5 * (psd[1:] + psd[:-1]) * np.diff(w))
    assert abs(area / t.sigma[0] ** 2 - 1) < 1e-4


def test_predicted_variance_bounds_a_long_record():
    # 20 independent 600 s records: the ensemble mean of the sample variance of w lies within
    # 5 standard errors of the predicted variance (the standard error from the spread of the
    # 20 records themselves).
    opts = {**BASE, "duration": 600.0}
    pv = turb.predicted_variance("dryden", **{k: v for k, v in opts.items() if k != "duration"})
    var = np.array([turb.gust("dryden", realization=r, **opts)[1][:, 2].var() for r in range(20)])
    se = var.std(ddof=1) / np.sqrt(var.size)
    assert abs(var.mean() - pv[2]) < 5 * se, (var.mean(), pv[2], se)


def test_arrays_are_handed_over_without_a_copy():
    _, g, _ = turb.gust("dryden", **BASE)
    assert g.flags.c_contiguous and not g.flags.owndata
    assert not isinstance(g.base, np.ndarray), "the buffer is Rust's, not a copied numpy array"
