"""Python against a hostile or careless user: Ctrl-C stops long work within a second of the
next block; complex records give SciPy's two-sided spectra; an FFT length that would not
fit is refused before any allocation."""

import _thread
import threading
import time
import warnings

import numpy as np
import pytest
import scipy.signal

import turb
from conftest import SMALL_SCENARIO as SCENARIO

GUST = {"altitude": 100.0, "w20": 30.0, "airspeed": 60.0, "span": 40.0, "dt": 0.01}


def _interrupt_after(seconds):
    """Raises KeyboardInterrupt in the main thread after ``seconds`` (as Ctrl-C does);
    returns the moment it was sent (a one-element list, filled when it is)."""
    sent = []

    def fire():
        sent.append(time.monotonic())
        _thread.interrupt_main()

    threading.Timer(seconds, fire).start()
    return sent


def test_ctrl_c_stops_an_unbounded_ensemble_within_a_second():
    config = turb.gust_config("dryden", **GUST)
    sent = _interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        turb.ensemble(config, 2**50, 4)
    stopped = time.monotonic()
    assert sent, "the interrupt was sent"
    assert stopped - sent[0] < 1.0, f"stopped {stopped - sent[0]:.2f} s after Ctrl-C"
    # The module still works afterwards.
    stats = turb.ensemble(config, 1000, 8)
    assert stats["realizations"] == 8


def test_ctrl_c_stops_a_scenario_and_leaves_the_output_folder(tmp_path):
    # A million realizations of the source: seconds of work, asked to stop between batches.
    long = SCENARIO.replace('span_ft = 26.0', 'span_ft = 26.0\nrealizations = 1000000')
    scenario = tmp_path / "s.toml"
    scenario.write_text(long)
    out = tmp_path / "out"
    sent = _interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        turb.run_scenario(scenario, out)
    assert time.monotonic() - sent[0] < 1.0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.toml"], "no output, staging or lock"


@pytest.mark.parametrize("detrend", ["constant", "linear", False])
@pytest.mark.parametrize("average", ["mean", "median"])
def test_complex_records_give_scipys_two_sided_spectra(detrend, average):
    rng = np.random.default_rng(3)
    z = rng.standard_normal(3000) + 1j * rng.standard_normal(3000) + 0.3 * np.exp(0.7j * np.arange(3000))
    w = rng.standard_normal(3000) + 0.5 * z
    kw = {"fs": 50.0, "nperseg": 256, "detrend": detrend}
    with pytest.warns(UserWarning, match="Input data is complex"):
        f, p = turb.welch(z, average=average, **kw)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fs, ps = scipy.signal.welch(z, average=average, **kw)
        _, cs = scipy.signal.csd(z, w, average=average, **kw)
        _, hs = scipy.signal.coherence(z, w, **kw)
    assert f.shape == (256,) and np.array_equal(f, fs)
    np.testing.assert_allclose(p, ps, rtol=1e-10, atol=0)
    with pytest.warns(UserWarning):
        _, c = turb.csd(z, w, average=average, **kw)
    np.testing.assert_allclose(c, cs, rtol=1e-10, atol=1e-12 * np.abs(cs).max())
    with pytest.warns(UserWarning):
        _, h = turb.coherence(z, w, **kw)
    np.testing.assert_allclose(h, hs, rtol=1e-9, atol=1e-12)


def test_an_fft_length_that_would_not_fit_is_refused_before_allocation():
    x = np.ones(300)
    t0 = time.monotonic()
    try:
        turb.set_max_memory("4GiB")
        with pytest.raises(ValueError, match=r"nfft 1073741824 .*needs about .*set by turb.set_max_memory\(\)"):
            turb.welch(x, nperseg=64, nfft=2**30)
        with pytest.raises(ValueError, match="needs about"):
            turb.coherence(x, x, nperseg=64, nfft=10**8)
    finally:
        turb.set_max_memory(None)
    assert time.monotonic() - t0 < 2.0

