"""fmi2GetFMUstate / fmi2SetFMUstate and (de)serialization, through fmpy's
FMU2Slave as a hand-written master.

Scenario for all: start at 50 m, fly a deterministic manoeuvre (oscillating
rotor commands and a gust, quadfmu.manoeuvre) in 1 ms steps, save the state at
t = 1 s, record every Real output after each step to t = 2 s, go back to the
saved state and fly t = 1..2 s again with the same inputs. Re-running from a
restored state must be *bit-identical*: the FMU is deterministic code, and a
master that uses states (step rejection, iterative co-simulation) relies on
getting exactly the same answer twice. No tolerance anywhere in this file.
"""
from ctypes import byref

import numpy as np
import pytest

import quadfmu
from quadfmu import Quad, first_difference, same_bits

# a crash inside the FMU fails only the test that caused it (conftest.py)
pytestmark = pytest.mark.isolated

H = 0.001  # the contract's communication step
N = 1000   # 1 s


@pytest.fixture
def scenario(md):
    schedule = quadfmu.manoeuvre(0, quadfmu.hover_speed(md))
    return schedule, quadfmu.real_outputs(md)


def start_at_1s(unzipdir, md, schedule, name="quad", extra=None):
    q = Quad(unzipdir, md, name)
    q.initialize({"z0": -50.0, **(extra or {})})
    q.run(0, N, H, schedule)
    return q


def assert_same(a, b, names, what):
    assert same_bits(a, b), f"{what}: {first_difference(a, b, names)}"


def test_get_set_fmu_state_round_trip_is_bit_exact(unzipdir, md, scenario, fmu_log):
    schedule, outputs = scenario
    q = start_at_1s(unzipdir, md, schedule)
    try:
        state = q.fmu.getFMUstate()
        at_1s = np.array([q.get_reals(outputs)])
        first = q.run(N, N, H, schedule, outputs)
        # non-vacuous: the manoeuvre really moved the vehicle in that second
        assert not same_bits(first[-1:], at_1s), "outputs at t=2 equal those at t=1"
        for name in ["phi", "theta", "x", "y", "omega_1"]:
            j = outputs.index(name)
            assert first[-1, j] != at_1s[0, j], f"{name} did not change between t=1 and t=2"

        q.fmu.setFMUstate(state)
        assert_same(np.array([q.get_reals(outputs)]), at_1s, outputs,
                    "outputs right after fmi2SetFMUstate")
        second = q.run(N, N, H, schedule, outputs)
        assert_same(first, second, outputs, "t=1..2 after restoring the state")

        # the same state can be restored again (it is a copy, not consumed)
        q.fmu.setFMUstate(state)
        third = q.run(N, N, H, schedule, outputs)
        assert_same(first, third, outputs, "t=1..2 after restoring the state a second time")
        q.fmu.freeFMUstate(state)
    finally:
        q.free()


def test_get_fmu_state_into_existing_state_overwrites_it(unzipdir, md, scenario, fmu_log):
    """fmi2GetFMUstate with a non-NULL state pointer updates that state."""
    schedule, outputs = scenario
    q = start_at_1s(unzipdir, md, schedule)
    try:
        state = q.fmu.getFMUstate()
        q.run(N, N // 2, H, schedule)            # to t = 1.5
        at_15 = np.array([q.get_reals(outputs)])
        q.fmu.fmi2GetFMUstate(q.fmu.component, byref(state))  # reuse it
        first = q.run(N + N // 2, N // 2, H, schedule, outputs)
        q.fmu.setFMUstate(state)
        assert_same(np.array([q.get_reals(outputs)]), at_15, outputs, "state re-captured at t=1.5")
        second = q.run(N + N // 2, N // 2, H, schedule, outputs)
        assert_same(first, second, outputs, "t=1.5..2 from the overwritten state")
        q.fmu.freeFMUstate(state)
    finally:
        q.free()


def test_serialize_deserialize_same_instance(unzipdir, md, scenario, fmu_log):
    schedule, outputs = scenario
    q = start_at_1s(unzipdir, md, schedule)
    try:
        state = q.fmu.getFMUstate()
        blob = q.fmu.serializeFMUstate(state)
        assert len(blob) > 0
        assert q.fmu.serializeFMUstate(state) == blob, "serializing one state twice differs"
        q.fmu.freeFMUstate(state)

        first = q.run(N, N, H, schedule, outputs)
        restored = q.fmu.deSerializeFMUstate(blob)
        q.fmu.setFMUstate(restored)
        second = q.run(N, N, H, schedule, outputs)
        assert_same(first, second, outputs, "t=1..2 after deserializing into the same instance")

        # a deserialized state serializes back to the same bytes
        assert q.fmu.serializeFMUstate(restored) == blob
        q.fmu.freeFMUstate(restored)
    finally:
        q.free()


def test_deserialize_into_a_second_instance(unzipdir, md, scenario, fmu_log):
    """The serialized state moves a run to a fresh instance: B starts at
    default start values (on the ground), takes A's state at t=1 and must fly
    t=1..2 exactly as A does."""
    schedule, outputs = scenario
    a = start_at_1s(unzipdir, md, schedule, "A")
    b = Quad(unzipdir, md, "B").initialize()  # default z0 = 0
    try:
        at_1s = np.array([a.get_reals(outputs)])
        state = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(state)
        a.fmu.freeFMUstate(state)
        run_a = a.run(N, N, H, schedule, outputs)

        state_b = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(state_b)
        b.fmu.freeFMUstate(state_b)
        assert_same(np.array([b.get_reals(outputs)]), at_1s, outputs,
                    "B's outputs right after taking A's state")
        run_b = b.run(N, N, H, schedule, outputs)
        assert_same(run_a, run_b, outputs, "B (deserialized A state) vs A, t=1..2")
    finally:
        a.free()
        b.free()


def test_deserialized_state_carries_the_parameters(unzipdir, md, scenario, fmu_log):
    """FMI 2.0: the FMU state is everything needed to continue, parameters
    included. A flies with a heavier airframe and more drag; B, with the
    default parameters, takes A's state and must continue exactly like A."""
    schedule, outputs = scenario
    v = quadfmu.variable_map(md)
    changed = {"mass": float(v["mass"].start) * 1.05,
               "drag_area_x": float(v["drag_area_x"].start) * 3 + 0.01}
    a = start_at_1s(unzipdir, md, schedule, "A", extra=changed)
    b = Quad(unzipdir, md, "B").initialize()
    try:
        state = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(state)
        a.fmu.freeFMUstate(state)
        run_a = a.run(N, N, H, schedule, outputs)

        state_b = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(state_b)
        b.fmu.freeFMUstate(state_b)
        assert b.get_reals(list(changed) + ["z0"]) == list(changed.values()) + [-50.0], \
            "B's parameter values after taking A's state"
        run_b = b.run(N, N, H, schedule, outputs)
        assert_same(run_a, run_b, outputs, "B vs A with A's non-default parameters")
    finally:
        a.free()
        b.free()


def test_state_survives_free_of_another_state(unzipdir, md, scenario, fmu_log):
    """Two live states of one instance are independent copies."""
    schedule, outputs = scenario
    q = start_at_1s(unzipdir, md, schedule)
    try:
        s1 = q.fmu.getFMUstate()
        first = q.run(N, N, H, schedule, outputs)
        s2 = q.fmu.getFMUstate()  # at t = 2
        q.fmu.freeFMUstate(s2)
        q.fmu.setFMUstate(s1)
        second = q.run(N, N, H, schedule, outputs)
        assert_same(first, second, outputs, "restore s1 after freeing s2")
        q.fmu.freeFMUstate(s1)
    finally:
        q.free()
