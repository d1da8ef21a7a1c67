"""The FMI 2.0 co-simulation FMU (`cargo xtask fmu`) through FMPy: it validates, it
simulates to exactly what `turb wind` gives for the same trajectory, seed and step, a second
run after fmi2Reset repeats the first, and bad parameters, steps and states are fmi2Error
with a logged message, never a crash. The FMU is `$TURB_FMU` (`.ci/run` builds it)."""

import os
import pathlib

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy.fmi2 import FMU2Slave  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from conftest import REPO  # noqa: E402

OUTPUTS = ["u_ft_s", "v_ft_s", "w_ft_s", "p_rad_s", "q_rad_s", "r_rad_s"]
INPUTS = ["height_ft", "airspeed_ft_s", "phi_rad", "theta_rad", "psi_rad", "mean_wind_ft_s"]
DT, N = 0.01, 1500


def fmu_path():
    path = os.environ.get("TURB_FMU") or REPO / "target" / "turb-wind.fmu"
    if not pathlib.Path(path).exists():
        pytest.skip("no FMU: build it with `cargo xtask fmu` or set TURB_FMU")
    return str(path)


def climb():
    """States k = 0 .. N-1: from hover at 10 ft to 300 ft and 50 ft/s, banking and turning,
    with a mean wind at 20 ft of 25 ft/s (the test's W20: `turb wind`'s default mean wind)."""
    x = np.arange(N) / N
    return np.column_stack([10 + 290 * x, 50 * x, 0.2 * np.sin(4 * x), -0.04 * x, 1.2 * x,
                            np.full(N, 25.0)])


def test_the_fmu_validates():
    assert validate_fmu(fmu_path()) == []


def test_the_fmu_is_turb_wind_and_a_reset_repeats_it(turb_cli, tmp_path):
    path = fmu_path()
    states = climb()
    signal = np.zeros(N, dtype=[("time", np.float64)] + [(n, np.float64) for n in INPUTS])
    signal["time"] = np.arange(N) * DT
    for j, name in enumerate(INPUTS):
        signal[name] = states[:, j]
    params = {"model": "von-karman", "w20_ft_s": 25.0, "span_ft": 30.0, "seed": 7,
              "method": "exact", "wind_from_deg": 270.0, "dt_s": DT}
    result = fmpy.simulate_fmu(path, start_time=0.0, stop_time=(N - 1) * DT, output_interval=DT,
                               input=signal, start_values=params, output=OUTPUTS)
    assert len(result) == N
    # the outputs after step k were made with the inputs held over it, state k - 1 (module
    # docs of turb-fmu): the same as `turb wind` on the trajectory s0, s0, s1, .., s(N-2)
    held = np.vstack([states[:1], states[:-1]])
    traj = tmp_path / "traj.csv"
    rows = ["time,height,airspeed,phi,theta,psi"]
    rows += [",".join(repr(float(v)) for v in [k * DT, *held[k][:5]]) for k in range(N)]
    traj.write_text("\n".join(rows) + "\n")
    out = tmp_path / "wind.csv"
    turb_cli("wind", "--trajectory", traj, "--model", "von-karman", "--w20", 25, "--span", 30,
             "--seed", 7, "--method", "exact", "--wind-direction", 270, "-o", out)
    cli = np.genfromtxt(out, delimiter=",", names=True)
    for fmu_name, cli_name in zip(OUTPUTS, "uvwpqr"):
        scale = np.abs(cli[cli_name]).max()
        assert scale > 0
        np.testing.assert_allclose(result[fmu_name], cli[cli_name], rtol=0, atol=1e-12 * scale)

    # fmi2Reset, then the same parameters and inputs: the same record, bit for bit
    md = fmpy.read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(path),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="reset")
    slave.instantiate()

    def run():
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.setString([vr["model"]], ["von-karman"])
        slave.setString([vr["method"]], ["exact"])
        slave.setInteger([vr["seed"]], [7])
        slave.setReal([vr[k] for k in ("w20_ft_s", "span_ft", "wind_from_deg", "dt_s")],
                      [25.0, 30.0, 270.0, DT])
        slave.setReal([vr[n] for n in INPUTS], list(states[0]))
        slave.exitInitializationMode()
        got = [slave.getReal([vr[n] for n in OUTPUTS])]
        for k in range(N - 1):
            slave.setReal([vr[n] for n in INPUTS], list(states[k]))
            slave.doStep(k * DT, DT)
            got.append(slave.getReal([vr[n] for n in OUTPUTS]))
        return np.array(got)

    first = run()
    np.testing.assert_array_equal(first, np.column_stack([result[n] for n in OUTPUTS]))
    slave.reset()
    np.testing.assert_array_equal(run(), first)
    slave.terminate()
    slave.freeInstance()


def test_bad_parameters_steps_and_states_are_fmi2_errors():
    path = fmu_path()
    md = fmpy.read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode())

    unzipped = fmpy.extract(path)

    from fmpy.fmi2 import (
        fmi2CallbackAllocateMemoryTYPE,
        fmi2CallbackFreeMemoryTYPE,
        fmi2CallbackFunctions,
        fmi2CallbackLoggerTYPE,
    )

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(fmpy.free)

    def fresh(name):
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate(callbacks=callbacks)
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        return s

    s = fresh("bad-model")
    s.setString([vr["model"]], ["gusty"])
    with pytest.raises(Exception):
        s.exitInitializationMode()
    assert any("model" in m and "gusty" in m for m in messages), messages
    s.freeInstance()

    s = fresh("bad-step")
    s.exitInitializationMode()
    with pytest.raises(Exception):
        s.doStep(0.0, 2 * 0.01)
    assert any("communicationStepSize" in m for m in messages), messages
    s.setReal([vr["height_ft"]], [-5.0])
    with pytest.raises(Exception):
        s.doStep(0.0, 0.01)
    assert any("height_ft" in m for m in messages), messages
    with pytest.raises(Exception):
        s.setReal([vr["span_ft"]], [10.0])  # a parameter after initialization
    with pytest.raises(Exception):
        s.setReal([999], [1.0])
    s.terminate()
    s.freeInstance()
