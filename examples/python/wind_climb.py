"""The wind along a climb out of hover: Dryden turbulence whose intensities and scale
lengths follow the height (W20 = 15 ft/s), a logarithmic mean-wind profile from the west,
the airspeed rising from 0 to 60 ft/s (floored at 1 ft/s in hover).

    python examples/python/wind_climb.py
"""

import numpy as np

import turb

wind = turb.WindConfig("dryden", w20=15.0, span=4 * 26.83, dt=0.02, shear="log", wind_from_deg=270.0)
t = np.arange(7500) * 0.02
height, airspeed = 20.0 + 10.0 * t, np.minimum(0.5 * t, 60.0)
zero = np.zeros_like(t)
w = wind.record(height, airspeed, zero, zero, zero)
print("height_ft  airspeed_used_ft_s  sigma_u  L_u_ft  L_w_ft  mean_wind_ft_s  east_ft_s")
for k in list(range(0, t.size, 1500)) + [t.size - 1]:
    print(
        f"{height[k]:9.0f}  {w['airspeed_used'][k]:18.1f}  {w['sigma'][k, 0]:7.3f}  "
        f"{w['length'][k, 0]:6.0f}  {w['length'][k, 2]:6.0f}  {w['mean_wind'][k]:14.2f}  {w['ned'][k, 1]:9.2f}"
    )
