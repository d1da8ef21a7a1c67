"""turb.gust against the numpy + scipy.signal.lfilter pipeline doing the same job, in one run.

The job: 10^6 steps of the six Dryden components (u v w p q r) at 100 Hz, the ZOH forming
filters of MIL-F-8785C driven by four white-noise channels (U -> u, V -> v r, W -> w q,
P -> p), returned as an (n, 6) float64 array. The numpy pipeline draws the normals with
numpy's default generator (PCG64, as turb's streams are PCG), discretizes each transfer
function with scipy.signal.cont2discrete(method="zoh") and filters with lfilter: the way a
SciPy user would write it. Both are timed best of `REPEATS` with time.perf_counter.

    python turb-py/bench/bench_gust.py [steps]

Build turb in release for this (`pip install ./turb-py`, maturin's default profile).
"""

import math
import sys
import time

import numpy as np
import scipy.signal as ss

import turb

REPEATS = 5
CASE = {"altitude": 100.0, "w20": 30.0, "airspeed": 60.0, "span": 40.0, "dt": 0.01}


def dryden_filters(sigma, length, v, b):
    """(noise channel, numerator, denominator) of each component, s-domain, highest power
    first (the MIL-F-8785C forms of turb-filters' forming.rs, signs +q -r)."""
    su, sv, sw = sigma
    lu, lv, lw = length
    hu = ([su * math.sqrt(2 * lu / (math.pi * v))], [lu / v, 1.0])
    def second(s, l):
        k = s * math.sqrt(l / (math.pi * v))
        return np.array([k * math.sqrt(3) * l / v, k]), np.polymul([l / v, 1.0], [l / v, 1.0])
    hv, hw = second(sv, lv), second(sw, lw)
    kp = sw * math.sqrt(0.8 / v) * (math.pi / (4 * b)) ** (1 / 6) / lw ** (1 / 3)
    hp = ([kp], [4 * b / (math.pi * v), 1.0])
    hq = (np.polymul([1 / v, 0.0], hw[0]), np.polymul([4 * b / (math.pi * v), 1.0], hw[1]))
    hr = (np.polymul([-1 / v, 0.0], hv[0]), np.polymul([3 * b / (math.pi * v), 1.0], hv[1]))
    return [(0, *hu), (1, *hv), (2, *hw), (3, *hp), (2, *hq), (1, *hr)]


def numpy_gust(filters, dt, n, seed):
    """The numpy + lfilter pipeline: (n, 6) gusts."""
    rng = np.random.default_rng(seed)
    noise = rng.standard_normal((4, n)) * math.sqrt(math.pi / dt)  # intensity pi (forming.rs)
    out = np.empty((n, 6))
    for j, (channel, num, den) in enumerate(filters):
        numd, dend, _ = ss.cont2discrete((num, den), dt, method="zoh")
        out[:, j] = ss.lfilter(numd.ravel(), dend, noise[channel])
    return out


def best(f):
    times = []
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def main():
    n = int(float(sys.argv[1])) if len(sys.argv) > 1 else 1_000_000
    t = turb.turbulence("dryden", altitude=CASE["altitude"], w20=CASE["w20"], airspeed=CASE["airspeed"], span=CASE["span"])
    filters = dryden_filters(t.sigma, t.length, CASE["airspeed"], CASE["span"])
    duration = (n - 1) * CASE["dt"]
    ours = lambda: turb.gust("dryden", method="zoh", duration=duration, seed=1, **CASE)
    theirs = lambda: numpy_gust(filters, CASE["dt"], n, 1)
    _, g, _ = ours()
    h = theirs()
    assert g.shape == h.shape == (n, 6)
    pv = turb.predicted_variance("dryden", method="zoh", **CASE)
    print(f"steps {n}: std turb {np.round(g.std(axis=0), 4)}, numpy {np.round(h.std(axis=0), 4)}, predicted {np.round(np.sqrt(pv), 4)}")
    t_ours, t_theirs = best(ours), best(theirs)
    print(f"turb.gust          {t_ours * 1e3:8.1f} ms  {n / t_ours / 1e6:6.1f} M steps/s")
    print(f"numpy + lfilter    {t_theirs * 1e3:8.1f} ms  {n / t_theirs / 1e6:6.1f} M steps/s")
    print(f"ratio (numpy time / turb time): {t_theirs / t_ours:.2f}")


if __name__ == "__main__":
    main()
