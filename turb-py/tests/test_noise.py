"""Noise streams from Python (docs/noise-streams.md): the functions draw the command line's
streams (``turb.gust`` is ``turb gust``, ``turb.ceti`` is ``turb ceti``), different front
ends of one seed are independent, ``common_noise`` pairs them on purpose, and
``turb.iris_ade`` is ``turb ade --ceti iris-plus``."""

import io

import numpy as np
import scipy.signal as ss

import turb

GUST = dict(altitude=20.0, w20=15.0, airspeed=15.0, span=26.0, dt=0.01, duration=600.0)


def _csv(text):
    data = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, ndmin=2)
    names = text.splitlines()[0].split(",")
    return names, data


def _band_coherence(x, y):
    f, c = ss.coherence(x, y, fs=100.0, nperseg=1024)
    band = (f >= 0.1) & (f <= 20.0)
    # the bound for independent records (turb-study/tests/noise_streams.rs): 1 / K_eff plus
    # five standard deviations of a band mean of M / 2 independent bins
    k = (len(x) - 512) // 512
    k_eff = k / (1 + 2 * 0.167**2)
    return c[band].mean(), (1 / k_eff) * (1 + 5 / np.sqrt(band.sum() / 2))


def test_gust_and_ceti_of_one_seed_are_independent_unless_paired():
    _, g, _ = turb.gust("dryden", seed=7, **GUST)
    _, d, names = turb.ceti("uh60", sigma=3.0, u0=15.0, dt=0.01, duration=600.0, seed=7)
    assert names == ["lat", "lon", "ped", "col"]
    for i in range(3):
        mean, bound = _band_coherence(g[:, i], d[:, i])
        assert mean < bound, (i, mean, bound)
    _, paired, _ = turb.ceti("uh60", sigma=3.0, u0=15.0, dt=0.01, duration=600.0, seed=7, common_noise="gust")
    mean, bound = _band_coherence(g[:, 0], paired[:, 0])
    assert mean > 0.9, "drawing turb gust's stream: the old 0.998"


def test_the_python_streams_are_the_command_lines(turb_cli):
    _, g, _ = turb.gust("dryden", seed=3, **{**GUST, "duration": 2.0})
    args = ["gust", "--model", "dryden", "--seed", "3"]
    args += [x for k, v in {**GUST, "duration": 2.0}.items() for x in ("--" + k, str(v))]
    _, cli = _csv(turb_cli(*args).stdout)
    np.testing.assert_array_equal(g, cli[:, 1:])
    _, other, _ = turb.gust("dryden", seed=3, common_noise="sources.gust", **{**GUST, "duration": 2.0})
    _, cli2 = _csv(turb_cli(*args, "--common-noise", "sources.gust").stdout)
    np.testing.assert_array_equal(other, cli2[:, 1:])
    assert not np.array_equal(other, g)


def test_iris_ade_is_the_command_lines(turb_cli):
    _, lon, names = turb.ceti("iris-plus", dt=0.01, duration=20.0, seed=4)
    assert names == ["lon"]
    gusts, diagnostics = turb.iris_ade(lon[:, 0], 0.01)
    args = ["ade", "--ceti", "iris-plus", "--sigma", "3", "--u0", "15", "--dt", "0.01", "--duration", "20", "--seed", "4"]
    _, cli = _csv(turb_cli(*args).stdout)
    np.testing.assert_array_equal(gusts, cli[:, 1:])
    assert diagnostics["rank"] == 1 and diagnostics["q_per_delta"] == 0.0
    assert np.all(gusts[:, 1:4] == 0.0) and np.all(gusts[:, 5] == 0.0)
