"""A misspelt keyword raises TypeError naming it, in every public function, constructor and
method of the package (python-control's ``kwargs_test.py`` is the model): each is called
once with arguments that work and once more with an extra keyword. The table must cover
every public callable the package exports, so a new one cannot be left out."""

import inspect

import numpy as np
import pytest

import turb

from conftest import SMALL_SCENARIO

BAD = "misspelt_keyword"
GUST = {"airspeed": 15.0, "span": 26.0, "altitude": 20.0, "w20": 15.0}


@pytest.fixture(scope="module")
def calls(tmp_path_factory):
    """Every public callable -> (callable, args, kwargs) of a call that succeeds."""
    tmp = tmp_path_factory.mktemp("kwargs")
    scenario = tmp / "s.toml"
    scenario.write_text(SMALL_SCENARIO)
    t = turb.Turbulence("dryden", **GUST)
    cfg = turb.gust_config("dryden", dt=0.1, **GUST)
    v = turb.vehicle("uh60")
    wind = turb.WindConfig("dryden", span=26.0, dt=0.1, w20=15.0)
    path = (np.full(4, 50.0), np.full(4, 20.0), np.zeros(4), np.zeros(4), np.zeros(4))
    x = np.random.default_rng(0).standard_normal(128)
    system = ([[-1.0]], [[1.0]], [[1.0]], [[0.0]])
    _, controls, _ = turb.ceti("uh60", dt=0.1, duration=1.0, sigma=3.0, u0=15.0)
    _, lon, _ = turb.ceti("iris-plus", dt=0.1, duration=1.0)
    point = turb.sweep.grid({**GUST, "model": "dryden", "dt": 0.1, "duration": 1.0}, seed=[1], realization=[0])[0]
    return {
        "turbulence": (turb.turbulence, ("dryden",), GUST),
        "gust_config": (turb.gust_config, ("dryden",), {**GUST, "dt": 0.1}),
        "gust": (turb.gust, ("dryden",), {**GUST, "dt": 0.1, "duration": 1.0}),
        "field": (turb.field, ({"a": (0.0, 0.0, 0.0)}, "dryden"), {**GUST, "dt": 0.1, "duration": 1.0}),
        "modal_field": (turb.modal_field, ("dryden",), {**GUST, "dt": 0.1, "duration": 1.0, "points": {"a": (0.0, 0.0, 0.0)}}),
        "spectrum": (turb.spectrum, ("w", [1.0], "dryden"), GUST),
        "predicted_variance": (turb.predicted_variance, ("dryden",), {**GUST, "dt": 0.1}),
        "ensemble": (turb.ensemble, (cfg, 16, 2), {}),
        "welch": (turb.welch, (x,), {"nperseg": 32}),
        "csd": (turb.csd, (x, x), {"nperseg": 32}),
        "coherence": (turb.coherence, (x, x), {"nperseg": 32}),
        "c2d": (turb.c2d, (*system, 0.1), {}),
        "lsim": (turb.lsim, (system, np.zeros(3), [0.0, 0.1, 0.2]), {}),
        "vehicle": (turb.vehicle, ("uh60",), {}),
        "ceti": (turb.ceti, ("uh60",), {"dt": 0.1, "duration": 1.0, "sigma": 3.0, "u0": 15.0}),
        "ade": (turb.ade, (controls, v), {}),
        "iris_ade": (turb.iris_ade, (lon[:, 0], 0.1), {}),
        "run_scenario": (turb.run_scenario, (str(scenario), str(tmp / "out")), {}),
        "set_max_memory": (turb.set_max_memory, (), {}),
        "Turbulence": (turb.Turbulence, ("dryden",), GUST),
        "Turbulence.spectrum": (t.spectrum, ("w", np.array([1.0])), {}),
        "Turbulence.config": (t.config, (), {"dt": 0.1}),
        "GustConfig.record": (cfg.record, (1.0,), {}),
        "GustConfig.generator": (cfg.generator, (), {}),
        "GustConfig.predicted_variance": (cfg.predicted_variance, (), {}),
        "GustConfig.statistics": (cfg.statistics, (1.0,), {}),
        "GustConfig.batch": (cfg.batch, (4,), {}),
        "GustConfig.ensemble": (cfg.ensemble, (16, 2), {}),
        "GustBatch.step": (cfg.batch(4).step, (), {}),
        "GustBatch.fill": (cfg.batch(4).fill, (3,), {}),
        "GustGenerator": (turb.GustGenerator, ("dryden",), {**GUST, "dt": 0.1}),
        "GustGenerator.from_config": (turb.GustGenerator.from_config, (cfg,), {}),
        "GustGenerator.step": (turb.GustGenerator.from_config(cfg).step, (), {}),
        "GustGenerator.fill": (turb.GustGenerator.from_config(cfg).fill, (3,), {}),
        "Vehicle.modes": (v.modes, (), {}),
        "Vehicle.stabilize_mirror": (v.stabilize_mirror, (), {}),
        "Vehicle.stabilize_acah": (v.stabilize_acah, (), {}),
        "Vehicle.to_json": (v.to_json, (), {}),
        "WindConfig": (turb.WindConfig, ("dryden",), {"span": 26.0, "dt": 0.1, "w20": 15.0}),
        "WindConfig.record": (wind.record, path, {}),
        "WindConfig.environment": (wind.environment, (20.0, 50.0), {}),
        "WindEnvironment.step": (wind.environment(20.0, 50.0).step, (20.0, 50.0), {}),
        "sweep.grid": (turb.sweep.grid, ({**GUST, "model": "dryden"},), {"seed": [1], "realization": [0]}),
        "sweep.run_point": (turb.sweep.run_point, (point,), {}),
        "sweep.realization_statistics": (turb.sweep.realization_statistics, (point["config"], 1, 0), {}),
    }


def public_callables():
    """The public functions and classes of `turb` and `turb.sweep`, and the public methods
    of the classes (constructors by the class's name; a class without one is left out)."""
    names = []
    for name in turb.__all__:
        obj = getattr(turb, name)
        if inspect.ismodule(obj):
            names += [f"{name}.{f}" for f in obj.__dict__ if not f.startswith("_") and inspect.isfunction(obj.__dict__[f]) and obj.__dict__[f].__module__ == obj.__name__]
        elif inspect.isclass(obj):
            try:
                obj()
            except TypeError as e:
                if "cannot create" not in str(e):  # made by the library, not by a user
                    names.append(name)
            else:  # pragma: no cover - every class takes arguments
                names.append(name)
            names += [f"{name}.{m}" for m in dir(obj) if not m.startswith("_") and callable(getattr(obj, m))]
        elif callable(obj):
            names.append(name)
    return names


def test_the_table_covers_every_public_callable(calls):
    assert sorted(public_callables()) == sorted(calls)


def test_every_call_of_the_table_works(calls):
    for name, (f, args, kwargs) in calls.items():
        f(*args, **kwargs)


def takes_no_arguments(f):
    """Whether `f` takes no argument at all (its TypeError cannot name a keyword)."""
    try:
        return not inspect.signature(f).parameters
    except ValueError:
        return False


@pytest.mark.parametrize("name", sorted(public_callables()))
def test_a_misspelt_keyword_is_a_type_error_naming_it(calls, name):
    f, args, kwargs = calls[name]
    with pytest.raises(TypeError) as e:
        f(*args, **kwargs, **{BAD: 1})
    message = str(e.value)
    # A callable without parameters may say that it takes none (PyO3's methods do).
    no_keywords = takes_no_arguments(f) and "takes no keyword arguments" in message
    assert BAD in message or no_keywords, message
