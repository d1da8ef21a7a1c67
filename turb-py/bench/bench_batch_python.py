"""GustBatch from Python against the Rust kernel: realization-steps per second of
`GustConfig.batch(N).fill(S)` (a new (S, 6, N) array each call), `fill(S, out=buffer)` (one
reused array) and a loop of `step()` calls (a new (6, N) array each), for N = 64 to 10,000
lanes and S = 2^20 / N steps (Dryden ZOH, the Rust criterion group `gust-batch`). Best of 5
(bench_gust.best). Build turb in release (`pip install ./turb-py`) and run beside
`cargo bench -p turb-filters --bench gust -- gust-batch`:

    python turb-py/bench/bench_batch_python.py
"""

import numpy as np

import turb
from bench_gust import best

DT = 0.01


def main():
    cfg = turb.gust_config("dryden", altitude=20.0, w20=15.0, airspeed=15.0, span=26.0, dt=DT, seed=1)
    print("GustBatch, Dryden ZOH, realization-steps per second (M/s):")
    print("      N   fill(n)  fill(n, out=)   step() loop")
    for lanes in [64, 256, 1024, 4096, 10000]:
        steps = (1 << 20) // lanes
        b = cfg.batch(lanes)
        fresh = best(lambda: b.fill(steps))
        buf = np.empty((steps, 6, lanes))
        reused = best(lambda: b.fill(steps, out=buf))

        def loop():
            for _ in range(steps):
                b.step()

        stepped = best(loop)
        work = lanes * steps / 1e6
        print(f"  {lanes:5d}  {work / fresh:8.2f}  {work / reused:13.2f}  {work / stepped:12.2f}")


if __name__ == "__main__":
    main()
