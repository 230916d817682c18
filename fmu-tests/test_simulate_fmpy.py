"""fmpy.simulate_fmu: the FMU hovers on its own for 10 s."""
import numpy as np
import pytest
import fmpy

import quadfmu

# a crash inside the FMU fails only the test that caused it (conftest.py)
pytestmark = pytest.mark.isolated

# 1 mm over 10 s: the contract's acceptance bound for an unattended hover.
# (It needs the omega_cmd start values to be the hover speed to ~1e-6
# relative: 0.5*a*t^2 <= 1 mm at t = 10 s means a residual acceleration
# below 2e-5 m/s^2.)
ALTITUDE_TOL = 1e-3
# Four equal rotor speeds give no net moment and, level, no horizontal
# force; what remains is round-off. 1e-9 rad (or m, m/s, rad/s) is a
# million times double-precision noise on O(1) quantities yet far below any
# physical effect, so a sign or asymmetry bug cannot hide under it.
LEVEL_TOL = 1e-9


def test_hover_10s_at_50m(fmu_path, md, fmu_log):
    outputs = quadfmu.real_outputs(md)
    result = fmpy.simulate_fmu(
        str(fmu_path),
        validate=False,  # validation is test_model_description's job
        start_values={"z0": -50.0},
        stop_time=10.0,
        output_interval=0.001,  # = the communication step: 10 000 doSteps
        output=outputs,
    )
    # fmpy builds its time grid in floating point: 1e-9 s absorbs that
    # round-off (~1e-12) and nothing else, as the grid step is 1e-3 s
    assert np.isclose(result["time"][-1], 10.0, rtol=0, atol=1e-9)
    assert len(result) == 10001

    for name in outputs:
        assert np.all(np.isfinite(result[name])), f"{name} is not finite"

    alt = result["altitude"]
    worst = np.max(np.abs(alt - 50.0))
    assert worst <= ALTITUDE_TOL, f"altitude left 50 m by {worst:.3e} m"
    assert np.array_equal(result["altitude"], -result["z"]), "altitude != -z"

    for name in ["phi", "theta", "psi", "p", "q", "r", "x", "y", "u", "v", "v_n", "v_e",
                 "inclination"]:
        worst = np.max(np.abs(result[name]))
        assert worst <= LEVEL_TOL, f"{name} drifted to {worst:.3e} in hover"

    errors = [m for m in fmu_log if m.status >= quadfmu.fmi2Error]
    assert errors == [], "the FMU logged errors:\n" + "\n".join(map(str, errors))
