"""The first program, in Python: von Karman gusts at the thesis's Table 2 (20 ft above
ground, W20 = 15 ft/s, hovering in a 15 ft/s wind) into the stabilized UH-60, and the Welch
PSD of its pitch rate q.

    python examples/python/first_gusts.py [DURATION_S]
"""

import sys

import numpy as np

import turb

duration = float(sys.argv[1]) if len(sys.argv) > 1 else 600.0
time, gusts, names = turb.gust(
    "von-karman", altitude=20.0, w20=15.0, airspeed=15.0, span=4 * 26.83,
    dt=0.01, duration=duration, method="exact", seed=1,
)
uh60, _gain = turb.vehicle("uh60").stabilize_mirror()
system = (uh60.A, uh60.Bt, uh60.C, np.zeros((uh60.C.shape[0], 6)))
_, y, _ = turb.lsim(system, gusts, time)
q = y[:, uh60.output_names.index("q")]
f, psd = turb.welch(q, fs=100.0, nperseg=4096)
peak = 1 + np.argmax(psd[1:])
print(f"UH-60 q RMS {np.sqrt(np.mean(q**2)):.5f} rad/s; q PSD peaks at {f[peak]:.3f} Hz ({psd[peak]:.3e} (rad/s)^2/Hz)")
