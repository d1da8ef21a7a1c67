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
