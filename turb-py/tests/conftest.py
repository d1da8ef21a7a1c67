"""Shared helpers: the `turb` command line of this checkout, as the oracle the Python
package must equal bit for bit."""

import os
import pathlib
import shutil
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def _cli_command():
    """`$TURB_BIN`, else the workspace's built binary, else `cargo run -p turb-cli`."""
    if os.environ.get("TURB_BIN"):
        return [os.environ["TURB_BIN"]]
    for profile in ("debug", "release"):
        exe = REPO / "target" / profile / "turb"
        if exe.exists():
            return [str(exe)]
    if shutil.which("cargo"):
        return ["cargo", "run", "-q", "-p", "turb-cli", "--"]
    pytest.skip("no turb binary: set TURB_BIN or build the workspace")


@pytest.fixture(scope="session")
def turb_cli():
    """Runs `turb ARGS...`; returns the CompletedProcess (text)."""
    command = _cli_command()

    def run(*args, check=True):
        p = subprocess.run(command + [str(a) for a in args], cwd=REPO, capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"turb {' '.join(map(str, args))} failed: {p.stderr}")
        return p

    return run


# A small scenario: von Karman gusts (covariance-exact, 3 ft/s, L 500 ft, 60 ft/s) for 5 s at
# 0.05 s, Welch segments of 64 (test_errors, test_hostile).
SMALL_SCENARIO = """[scenario]
name = "s"
title = "t"
dt_s = 0.05
duration_s = 5.0
seed = 0

[sources.gust]
kind = "theoretical"
model = "von-karman"
method = "exact"
sigma_ft_s = 3.0
length_ft = 500.0
airspeed_ft_s = 60.0
span_ft = 26.0

[analysis.welch]
nperseg = 64
"""
