"""Instance life cycle through fmpy's FMU2Slave: reset, several instances in
one process, and an FMU unpacked under a path with spaces and non-ASCII
characters. Comparisons between runs are bit-exact (same inputs, same
deterministic code: there is nothing a tolerance could legitimately absorb)."""
import math
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract
from fmpy.fmi1 import FMICallException

import quadfmu
from quadfmu import Quad, first_difference, same_bits

# a crash inside the FMU fails only the test that caused it (conftest.py)
pytestmark = pytest.mark.isolated

H = 0.001
N = 2000  # 2 s


def fly(q, schedule, outputs, start_values):
    q.initialize(start_values)
    return q.run(0, N, H, schedule, outputs)


def test_reset_then_rerun_is_bit_identical(unzipdir, md, fmu_log):
    schedule = quadfmu.manoeuvre(0, quadfmu.hover_speed(md))
    outputs = quadfmu.real_outputs(md)
    start = {"z0": -50.0}
    with Quad(unzipdir, md) as q:
        first = fly(q, schedule, outputs, start)
        q.fmu.terminate()
        q.fmu.reset()
        # after fmi2Reset every variable is back at its start value (read in
        # initialization mode: fmi2GetReal is not allowed in Instantiated)
        q.fmu.setupExperiment(startTime=0.0)
        q.fmu.enterInitializationMode()
        for name in ["z0", "mass", "omega_cmd_1", "wind_n"]:
            assert q.get(name) == float(md_start(md, name)), f"{name} not reset to its start value"
        q.set(start)
        q.fmu.exitInitializationMode()
        second = q.run(0, N, H, schedule, outputs)
        assert same_bits(first, second), "rerun after fmi2Reset: " + first_difference(first, second, outputs)
        # reset straight from step mode (no terminate) works as well
        q.fmu.reset()
        third = fly(q, schedule, outputs, start)
        assert same_bits(first, third), "rerun after reset from step mode: " + first_difference(first, third, outputs)
    with Quad(unzipdir, md, "fresh") as fresh:
        fourth = fly(fresh, schedule, outputs, start)
    assert same_bits(first, fourth), "fresh instance vs first run: " + first_difference(first, fourth, outputs)


def md_start(md, name):
    return quadfmu.variable_map(md)[name].start


def test_two_instances_are_independent(unzipdir, md, fmu_log):
    hover = quadfmu.hover_speed(md)
    outputs = quadfmu.real_outputs(md)
    sched_a, sched_b = quadfmu.manoeuvre(0, hover), quadfmu.manoeuvre(1, hover)
    start_a, start_b = {"z0": -50.0}, {"z0": -20.0, "mass": float(md_start(md, "mass")) * 1.1}

    with Quad(unzipdir, md, "solo_A") as q:
        solo_a = fly(q, sched_a, outputs, start_a)
    with Quad(unzipdir, md, "solo_B") as q:
        solo_b = fly(q, sched_b, outputs, start_b)
    assert not same_bits(solo_a, solo_b)

    a = Quad(unzipdir, md, "A")
    b = Quad(unzipdir, md, "B")
    try:
        # initialise interleaved too: B's start values must not leak into A
        a.fmu.setupExperiment(startTime=0.0)
        b.fmu.setupExperiment(startTime=0.0)
        a.fmu.enterInitializationMode()
        b.fmu.enterInitializationMode()
        a.set(start_a)
        b.set(start_b)
        b.fmu.exitInitializationMode()
        a.fmu.exitInitializationMode()
        rec_a, rec_b = np.empty_like(solo_a), np.empty_like(solo_b)
        for k in range(N):
            t = k * H
            a.set(sched_a(t))
            b.set(sched_b(t))
            b.fmu.doStep(t, H)  # B first: the order must not matter
            a.fmu.doStep(t, H)
            rec_a[k] = a.get_reals(outputs)
            rec_b[k] = b.get_reals(outputs)
    finally:
        a.free()
        b.free()
    assert same_bits(rec_a, solo_a), "A interleaved vs solo: " + first_difference(rec_a, solo_a, outputs)
    assert same_bits(rec_b, solo_b), "B interleaved vs solo: " + first_difference(rec_b, solo_b, outputs)


def test_freeing_one_instance_leaves_the_other_running(unzipdir, md, fmu_log):
    schedule = quadfmu.manoeuvre(0, quadfmu.hover_speed(md))
    outputs = quadfmu.real_outputs(md)
    with Quad(unzipdir, md, "solo") as q:
        solo = fly(q, schedule, outputs, {"z0": -50.0})
    a = Quad(unzipdir, md, "A")
    b = Quad(unzipdir, md, "B")
    try:
        a.initialize({"z0": -50.0})
        b.initialize({"z0": -10.0})
        first = a.run(0, N // 2, H, schedule, outputs)
        b.run(0, 10, H, schedule)
        b.free()  # drops B (fmpy also dlcloses once; A still holds the library)
        rest = a.run(N // 2, N - N // 2, H, schedule, outputs)
    finally:
        a.free()
        b.free()
    both = np.vstack([first, rest])
    assert same_bits(both, solo), "A after B was freed: " + first_difference(both, solo, outputs)


def test_unpacked_under_path_with_spaces_and_unicode(fmu_path, md, tmp_path, fmu_log):
    target = Path(tmp_path, "with space", "ünïcode")
    target.mkdir(parents=True)
    extract(str(fmu_path), target)
    # fmpy passes resourceLocation as Path.as_uri(): percent-encoded UTF-8
    # (".../with%20space/%C3%BCn%C3%AFcode/resources"); the FMU must decode it
    with Quad(target, md, "ünïcode instance") as q:
        q.initialize({"z0": -50.0})
        q.run(0, 1000, H)
        alt, phi = q.get("altitude"), q.get("phi")
    # the hover bounds of test_simulate_fmpy: 1 mm is the contract's bound
    # for an unattended hover; 1e-9 rad is round-off level for a plant with
    # no net moment in symmetric hover
    assert math.isfinite(alt) and abs(alt - 50.0) <= 1e-3
    assert abs(phi) <= 1e-9
    errors = [m for m in fmu_log if m.status >= quadfmu.fmi2Error]
    assert errors == [], "\n".join(map(str, errors))


def test_load_map_rotors_read_resources_under_unicode_path(fmu_path, md, tmp_path, fmu_log):
    """rotor_model = 2 reads loadmap_file from the resources directory named
    by the percent-encoded resource URI: instantiate under a path with spaces
    and non-ASCII characters, fly 0.1 s, everything finite and no error."""
    target = Path(tmp_path, "with space", "ünïcode")
    target.mkdir(parents=True)
    extract(str(fmu_path), target)
    with Quad(target, md, "loadmap") as q:
        q.initialize({"z0": -50.0, "rotor_model": 2})
        rows = q.run(0, 100, H, None, quadfmu.real_outputs(md))
    assert np.all(np.isfinite(rows))
    errors = [m for m in fmu_log if m.status >= quadfmu.fmi2Error]
    assert errors == [], "\n".join(map(str, errors))
