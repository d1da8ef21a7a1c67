"""turb.field against PyConTurb (PyPI `pyconturb`) on one job, timed in one run.

The job: 4, 16 and 64 points on a square grid 5 ft (1.524 m) apart across the flow,
600 s at 0.05 s (12000 steps), the low-altitude von Karman turbulence of MIL-F-8785C at
100 ft with W20 = 25 ft/s, flown at 40 ft/s, IEC 61400-1 coherence in all three
components. PyConTurb gets the same von Karman spectra as its `spec_func` (one-sided, per
Hz, in m^2/s^2/Hz), the same intensities as `sig_func`, the airspeed as `u_ref` and
`coh_model="iec3d"` with `l_c` = L_u (its v and w coherence lengths are 2.7/8.1 and
0.66/8.1 of that; the work per frequency does not depend on it). Both make the record
whole; PyConTurb's is periodic in 600 s, turb's is the overlap-add of three 819 s blocks.

Timed best of 3 with time.perf_counter; point-samples per second printed. Build turb in
release (`pip install ./turb-py`), `pip install pyconturb`, and run:

    python turb-py/bench/bench_field_pyconturb.py
"""

import math
import time

import numpy as np
import pandas as pd
from pyconturb import gen_turb

import turb

FT = 0.3048
DT, T, V_FT = 0.05, 600.0, 40.0
NT = int(round(T / DT))
DESCRIPTION = dict(altitude=100.0, w20=25.3, span=10.0)
A = 1 / (math.sqrt(math.pi) * math.gamma(5 / 6) / math.gamma(1 / 3))  # a / L, exactly


def grid(n):
    side = math.ceil(math.sqrt(n))
    c = (side - 1) / 2
    return [(f"p{k}", 0.0, 5.0 * (k % side - c), 5.0 * (k // side - c)) for k in range(n)]


def best(f, repeat=3):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def pyconturb_job(points, sigma_m, length_m, v_m):
    """PyConTurb's gen_turb on the same points, spectra, intensities and coherence."""
    cols = []
    for name, _, y, z in points:
        for k in range(3):
            cols.append((k, 0.0, y * FT, 100.0 * FT + z * FT))
    spat_df = pd.DataFrame(np.array(cols).T, index=["k", "x", "y", "z"],
                           columns=[f"{'uvw'[k]}_p{i // 3}" for i, (k, *_rest) in enumerate(cols)])

    def spec_func(f, spat_df, **kwargs):
        k = spat_df.loc["k"].values.astype(int)
        length = length_m[k]
        x = (A * length * 2 * math.pi * np.reshape(f, (-1, 1)) / v_m) ** 2
        lon = (2 * length / math.pi) / (1 + x) ** (5 / 6)
        lat = (length / math.pi) * (1 + 8 / 3 * x) / (1 + x) ** (11 / 6)
        per_rad_m = np.where(k == 0, lon, lat)  # (sigma 1) per rad/m
        return per_rad_m * 2 * math.pi / v_m  # per Hz

    def sig_func(spat_df, **kwargs):
        return sigma_m[spat_df.loc["k"].values.astype(int)]

    def run():
        gen_turb(spat_df, T=T, nt=NT, coh_model="iec3d", spec_func=spec_func, sig_func=sig_func,
                 u_ref=v_m, l_c=length_m[0], seed=1, nf_chunk=64)

    return run


def main():
    t = turb.turbulence("von-karman", airspeed=V_FT, **DESCRIPTION)
    sigma_m = np.array(t.sigma) * FT
    length_m = np.array(t.length) * FT
    print(f"job: {NT} steps of {DT} s, sigma {np.round(sigma_m, 3)} m/s, L {np.round(length_m, 1)} m")
    print(f"{'points':>6} {'turb s':>9} {'pyconturb s':>12} {'ratio':>7} {'turb Mpt/s':>11}")
    for n in (4, 16, 64):
        points = grid(n)
        ours = best(lambda: turb.field(points, "von-karman", airspeed=V_FT, dt=DT, duration=T - DT,
                                        coherence="iec", seed=1, **DESCRIPTION))
        theirs = best(pyconturb_job(points, sigma_m, length_m, V_FT * FT))
        print(f"{n:>6} {ours:>9.4f} {theirs:>12.4f} {theirs / ours:>7.1f} {NT * n / ours / 1e6:>11.2f}")


if __name__ == "__main__":
    main()
