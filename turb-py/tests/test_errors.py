"""Bad input raises ValueError, files OSError, with the command line's one-line message."""

import numpy as np
import pytest

import turb
from conftest import SMALL_SCENARIO as SCENARIO

GUST = {"altitude": 100.0, "w20": 30.0, "airspeed": 60.0, "span": 40.0, "dt": 0.01, "duration": 1.0}


def cli_message(turb_cli, *args):
    p = turb_cli(*args, check=False)
    assert p.returncode == 2 and p.stdout == ""
    line = p.stderr.strip()
    assert "\n" not in line and line.startswith("turb: ")
    return line[len("turb: "):]


@pytest.mark.parametrize(
    "key,value",
    [("altitude", -100.0), ("w20", float("nan")), ("airspeed", 0.0), ("span", float("inf"))],
)
def test_turbulence_errors_carry_the_cli_message(turb_cli, key, value):
    kw = {**GUST, key: value}
    with pytest.raises(ValueError) as e:
        turb.gust("dryden", **kw)
    args = ["gust", "--model", "dryden"] + [x for k, v in kw.items() for x in ("--" + k, v)]
    # The same message, the parameter named as each front end spells it: the keyword in
    # Python, the flag on the command line.
    assert str(e.value).startswith(f"{key} must be")
    assert cli_message(turb_cli, *args) == "--" + str(e.value)


def test_names_are_checked_with_the_librarys_message():
    with pytest.raises(ValueError, match="method 'zoo' is not one of"):
        turb.gust("dryden", method="zoo", **GUST)
    with pytest.raises(ValueError, match="window 'kaiser' is not one of hann"):
        turb.welch(np.ones(100), nperseg=50, window="kaiser")


def test_a_huge_record_is_refused_before_allocation():
    with pytest.raises(ValueError, match="above the cap"):
        turb.gust("dryden", **{**GUST, "duration": 1e12})
    try:
        turb.set_max_memory("1MB")
        with pytest.raises(ValueError, match=r"set by turb.set_max_memory\(\)"):
            turb.gust("dryden", **{**GUST, "duration": 1e4})
        with pytest.raises(ValueError, match="above the cap"):
            turb.GustGenerator("dryden", **{k: v for k, v in GUST.items() if k != "duration"}).fill(10**6)
    finally:
        turb.set_max_memory(None)
    with pytest.raises(ValueError, match="expected a size"):
        turb.set_max_memory("lots")


def test_non_finite_arrays_name_the_argument():
    a = np.array([[np.nan]])
    with pytest.raises(ValueError, match=r"A: entry \(0, 0\) is not finite"):
        turb.c2d(a, [[1.0]], [[1.0]], [[0.0]], 0.1)
    with pytest.raises(ValueError, match="fs must be finite"):
        turb.welch(np.ones(100), nperseg=50, fs=-1.0)


def test_counts_and_empty_records_are_value_errors():
    base = {k: v for k, v in GUST.items() if k != "duration"}
    with pytest.raises(ValueError, match="seed must be an integer >= 0, got -1"):
        turb.gust("dryden", seed=-1, **GUST)
    with pytest.raises(ValueError, match="realization must be an integer >= 0, got 1.5"):
        turb.gust("dryden", realization=1.5, **GUST)
    with pytest.raises(ValueError, match="n must be an integer >= 0, got -1"):
        turb.GustGenerator("dryden", **base).fill(-1)
    with pytest.raises(ValueError, match="at least one sample"):
        turb.welch(np.array([]))
    # fft's variance is that of a record: without its length it is an error, not zeros
    with pytest.raises(ValueError, match="n_steps must be >= 2 for the fft method"):
        turb.predicted_variance("von-karman", method="fft", **base)
    assert np.all(turb.predicted_variance("von-karman", method="fft", n_steps=4096, **base) > 0)


def test_files_raise_oserror(tmp_path):
    scenario = tmp_path / "s.toml"
    scenario.write_text(SCENARIO)
    keep = tmp_path / "mine"
    keep.mkdir()
    (keep / "notes.txt").write_text("the user's file")
    with pytest.raises(OSError) as e:
        turb.run_scenario(scenario, keep)
    assert "\n" not in str(e.value)
    assert (keep / "notes.txt").read_text() == "the user's file", "nothing turb did not write is touched"
    with pytest.raises(OSError):
        turb.vehicle(str(tmp_path / "missing.json"))

