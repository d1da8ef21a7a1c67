"""The CETI-ADE mapping of the thesis with its diagnostics: the UH-60 CETI control
histories (sigma = 3 ft/s, U0 = 15 ft/s) mapped to gusts through the pseudo-inverse of the
UH-60's gust matrix, with the singular values, the condition number and the residual.

    python examples/python/ceti_ade.py
"""

import numpy as np

import turb

time, controls, names = turb.ceti("uh60", sigma=3.0, u0=15.0, dt=0.01, duration=600.0, seed=1)
gusts, diagnostics = turb.ade(controls, turb.vehicle("uh60"), bt="columns")
print("singular values", np.round(diagnostics["singular_values"], 5))
print(f"rank {diagnostics['rank']}, condition {diagnostics['condition_number']:.3e}, residual {diagnostics['residual']:.3f}")
for name, column in zip(["u", "v", "w", "p", "q", "r"], gusts.T):
    print(f"{name}_t RMS {np.sqrt(np.mean(column**2)):.4f}")
