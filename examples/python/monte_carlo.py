"""A Monte Carlo ensemble with standard errors: 256 independent von Karman records of 60 s
(covariance-exact at 0.01 s), run in batches in the Rust core without storing them; the
realized RMS of each component against the generator's predicted RMS, judged by its
standard error (z).

    python examples/python/monte_carlo.py
"""

import numpy as np

import turb

config = turb.gust_config(
    "von-karman", altitude=20.0, w20=15.0, airspeed=15.0, span=107.3, dt=0.01, method="exact", seed=7
)
stats = turb.ensemble(config, 6001, 256)
predicted = np.sqrt(config.predicted_variance())
print("channel  rms +- se (256 records)     predicted  z")
for name, unit, rms, se, p in zip(stats["names"], stats["units"], stats["rms"], stats["rms_standard_error"], predicted):
    print(f"{name:7}  {rms:.5f} +- {se:.5f} {unit:6}  {p:.5f}    {(rms - p) / se:+.2f}")
