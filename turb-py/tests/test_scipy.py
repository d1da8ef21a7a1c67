"""turb's spectral analysis and LTI equal scipy.signal on random data to 1e-10 relative
(relative to the largest magnitude of SciPy's array, so that bins SciPy computes as ~1e-33,
such as the detrended DC bin, do not make the comparison meaningless)."""

import numpy as np
import pytest
import scipy.signal as ss

import turb

REL = 1e-10


def assert_rel(actual, expected):
    actual, expected = np.asarray(actual), np.asarray(expected)
    assert actual.shape == expected.shape, (actual.shape, expected.shape)
    scale = np.max(np.abs(expected))
    assert scale > 0
    err = np.max(np.abs(actual - expected))
    assert err <= REL * scale, f"max abs error {err:.3e} > {REL} x {scale:.3e}"


@pytest.fixture
def data():
    rng = np.random.default_rng(20261216)
    x = rng.standard_normal(6000).cumsum() * 0.01 + rng.standard_normal(6000)
    y = np.convolve(x, [0.5, 0.3, -0.2], mode="same") + 0.3 * rng.standard_normal(6000)
    return x, y


CASES = [
    {},
    {"fs": 100.0, "nperseg": 512},
    {"fs": 20.0, "nperseg": 300, "noverlap": 100, "nfft": 1024, "window": "hamming"},
    {"fs": 50.0, "nperseg": 256, "window": "blackman", "detrend": "linear"},
    {"fs": 50.0, "nperseg": 256, "window": "boxcar", "detrend": False},
    {"fs": 10.0, "nperseg": 400, "scaling": "spectrum"},
    {"fs": 10.0, "nperseg": 400, "return_onesided": False},
    {"fs": 10.0, "nperseg": 333, "average": "median"},
]


@pytest.mark.parametrize("kw", CASES)
def test_welch_equals_scipy(data, kw):
    x, _ = data
    f, p = turb.welch(x, **kw)
    f0, p0 = ss.welch(x, **kw)
    assert_rel(f, f0)
    assert_rel(p, p0)


@pytest.mark.parametrize("kw", CASES)
def test_csd_equals_scipy(data, kw):
    x, y = data
    f, p = turb.csd(x, y, **kw)
    f0, p0 = ss.csd(x, y, **kw)
    assert np.iscomplexobj(p)
    assert_rel(f, f0)
    assert_rel(p, p0)


@pytest.mark.parametrize("kw", [c for c in CASES if not {"scaling", "return_onesided", "average"} & set(c)])
def test_coherence_equals_scipy(data, kw):
    x, y = data
    f, c = turb.coherence(x, y, **kw)
    f0, c0 = ss.coherence(x, y, **kw)
    assert_rel(f, f0)
    assert_rel(c, c0)


def test_axis_and_batches_follow_scipy(data):
    x, y = data
    xx = np.stack([x, y, x - y]).T  # (6000, 3): time along axis 0
    f, p = turb.welch(xx, fs=10.0, nperseg=256, axis=0)
    f0, p0 = ss.welch(xx, fs=10.0, nperseg=256, axis=0)
    assert_rel(p, p0)
    f, p = turb.csd(xx.T, xx.T[::-1], fs=10.0, nperseg=256)
    f0, p0 = ss.csd(xx.T, xx.T[::-1], fs=10.0, nperseg=256)
    assert_rel(p, p0)


def test_short_record_cuts_nperseg_as_scipy(data):
    x = data[0][:100]
    with pytest.warns(UserWarning):
        f, p = turb.welch(x)
    with pytest.warns(UserWarning):
        f0, p0 = ss.welch(x)
    assert_rel(p, p0)


def random_system(rng, n=5, m=2, p=3):
    a = rng.standard_normal((n, n))
    a -= (np.max(np.linalg.eigvals(a).real) + 0.5) * np.eye(n)  # stable
    return a, rng.standard_normal((n, m)), rng.standard_normal((p, n)), rng.standard_normal((p, m))


@pytest.mark.parametrize("method", ["zoh", "foh", "bilinear"])
def test_c2d_equals_cont2discrete(method):
    rng = np.random.default_rng(7)
    sys = random_system(rng)
    for dt in (0.01, 0.3):
        ours = turb.c2d(*sys, dt, method)
        ref = ss.cont2discrete(sys, dt, method=method)
        for a, b in zip(ours[:4], ref[:4]):
            assert_rel(a, b)
        assert ours[4] == ref[4] == dt


@pytest.mark.parametrize("interp", [True, False])
def test_lsim_equals_scipy(interp):
    rng = np.random.default_rng(11)
    sys = random_system(rng)
    t = np.arange(0, 20.0, 0.05)
    u = np.column_stack([np.sin(1.3 * t), rng.standard_normal(t.size)])
    x0 = rng.standard_normal(5)
    tt, y, x = turb.lsim(sys, u, t, X0=x0, interp=interp)
    t0, y0, x0_ = ss.lsim(sys, u, t, X0=x0, interp=interp)
    assert_rel(tt, t0)
    assert_rel(y, y0)
    assert_rel(x, x0_)


def test_lsim_single_input_and_output_squeeze_as_scipy():
    rng = np.random.default_rng(3)
    a, b, c, d = random_system(rng, n=3, m=1, p=1)
    t = np.linspace(0, 5, 201)
    u = np.cos(2 * t)
    _, y, x = turb.lsim((a, b, c, d), u, t)
    _, y0, x0 = ss.lsim((a, b, c, d), u, t)
    assert y.shape == y0.shape == (201,)
    assert_rel(y, y0)
    assert_rel(x, x0)
