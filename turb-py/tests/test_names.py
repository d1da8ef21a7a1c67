"""The preset and CETI model lists are the library's (`Preset::NAMES`, `CetiKind::NAMES`,
exported as `turb.PRESETS` and `turb.CETI_MODELS`): Python's errors list exactly them, and the
command line's help lists the same names (`turb-cli/tests/names_once.rs` checks the help and
the scenario schema against the enums themselves)."""

import re

import pytest

import turb


def listed(message, opening, closing):
    """The comma-separated list between `opening` and `closing` in `message`."""
    m = re.search(re.escape(opening) + r"(.*?)" + re.escape(closing), message)
    assert m, message
    return m.group(1).split(", ")


def test_the_lists_are_the_known_names():
    assert turb.PRESETS[0] == "uh60" and "iris-plus-longitudinal" in turb.PRESETS
    assert turb.CETI_MODELS == ["uh60", "iris-plus"]


def test_python_errors_list_the_library_names():
    with pytest.raises(ValueError) as e:
        turb.vehicle("x")
    assert listed(str(e.value), "not a preset (", ")") == turb.PRESETS
    with pytest.raises(ValueError) as e:
        turb.ceti("x", dt=0.1, duration=1.0)
    assert listed(str(e.value) + "\n", "is not one of ", "\n") == turb.CETI_MODELS


def test_the_command_line_help_lists_the_same_names(turb_cli):
    vehicle = turb_cli("vehicle", "--help").stdout
    assert listed(vehicle, "[possible values: ", "]") == turb.PRESETS
    ceti = turb_cli("ceti", "--help").stdout
    line = next(l for l in ceti.splitlines() if l.strip().startswith("--model"))
    assert listed(line, "[possible values: ", "]") == turb.CETI_MODELS
