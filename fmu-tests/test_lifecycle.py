"""Memory and threads of one loaded FMU binary (c_host/lifecycle.c, plain C
against the official FMI 2.0 headers), for each FMU:

* many instances flown in parallel threads from one loaded .so give results
  bit-identical to the same flights in sequence (instances share nothing);
* repeated life cycles (instantiate, fly, FMU state round trip, reset, free)
  keep the resident memory flat;
* under valgrind (Debian's package, on every machine of this project), life
  cycles make no invalid access and lose no byte, and what the library keeps
  does not grow with the cycles. The number of cycles is
  $QUADROTOR_VALGRIND_CYCLES (default 20 and 40: valgrind runs the plant ~50x
  slower, mostly the load-map parse of every fmi2Instantiate).
"""
import os
import shutil
import subprocess
from pathlib import Path

import fmpy
import pytest

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "c_host" / "lifecycle.c"
FMI_HEADERS = Path(fmpy.__file__).resolve().parent / "c-code"


@pytest.fixture(scope="module")
def lifecycle_binary(tmp_path_factory):
    gcc = shutil.which("gcc")
    assert gcc, "gcc is needed to build the C host"
    exe = tmp_path_factory.mktemp("lifecycle") / "lifecycle"
    cmd = [gcc, "-std=c11", "-O1", "-g", "-Wall", "-Wextra", "-Werror", "-pthread", f"-I{FMI_HEADERS}",
           "-o", str(exe), str(SOURCE), "-ldl", "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, f"{' '.join(cmd)}\n{proc.stdout}{proc.stderr}"
    return exe


def models(request):
    """(unzip dir, model description, the input offset per thread) per FMU."""
    get = request.getfixturevalue
    return {
        "Quadrotor": lambda: (get("unzipdir"), get("md"), "omega_cmd_1"),
        "QuadrotorLinear": lambda: (get("lin_unzipdir"), get("lin_md"), "omega_cmd_1"),
        "Autopilot": lambda: (get("ap_unzipdir"), get("ap_md"), "altitude"),
        # its default is light turbulence: the altitude changes its scales
        "Wind": lambda: (get("wind_unzipdir"), get("wind_md"), "altitude"),
        # no input: its flights are all alike (the host checks only that
        # parallel and sequential ones are bit-identical)
        "Manoeuvre": lambda: (get("mn_unzipdir"), get("mn_md"), None),
    }


def args_for(binary, mode, count, steps, unzip, md, input_name):
    by_name = {v.name: v for v in md.modelVariables}
    outputs = [v.valueReference for v in md.modelVariables
               if v.causality == "output" and v.type == "Real"]
    return [str(binary), mode, str(count), str(unzip), md.coSimulation.modelIdentifier, md.guid,
            str(steps), "none" if input_name is None else str(by_name[input_name].valueReference),
            ",".join(map(str, outputs))]


@pytest.fixture(params=["Quadrotor", "QuadrotorLinear", "Autopilot", "Wind", "Manoeuvre"])
def model(request):
    return request.param, models(request)[request.param]()


def test_threads_from_one_loaded_binary_are_bit_identical_to_sequential_runs(lifecycle_binary, model):
    name, (unzip, md, input_name) = model
    proc = subprocess.run(args_for(lifecycle_binary, "threads", 16, 500, unzip, md, input_name),
                          capture_output=True, text=True, timeout=300)
    print(proc.stdout, proc.stderr)
    assert proc.returncode == 0, f"{name}: exit {proc.returncode}\n{proc.stdout}{proc.stderr}"
    assert "0 flights differ" in proc.stdout and proc.stdout.rstrip().endswith("LIFECYCLE PASS")


def probes(stdout, what):
    return [int(line.rsplit(":", 1)[1]) for line in stdout.splitlines() if line.startswith(f"{what} after")]


def test_memory_stays_flat_over_many_life_cycles(lifecycle_binary, model):
    """Instantiate, initialize, step, free, many times in one loaded binary:
    the bytes the allocator has handed out and not had back (glibc's
    mallinfo2 uordblks, in the host's process: the FMU's allocations
    included) do not grow. That is the leak measure; the resident size is
    printed too but not judged: it moves with the allocator's retained pages
    and with transparent huge pages collapsed by the kernel at its own time
    (measured on a loaded machine: +3.4 MiB between two probes, the heap in
    use unchanged)."""
    name, (unzip, md, input_name) = model
    # the plants parse their 4 MB map per instance
    cycles = 2000 if name in ("Autopilot", "Manoeuvre") else 200
    # glibc's per-thread cache holds freed chunks that mallinfo2 counts as
    # in use: off, so that what is counted is what the FMU and host hold
    env = dict(os.environ, GLIBC_TUNABLES="glibc.malloc.tcache_count=0")
    proc = subprocess.run(args_for(lifecycle_binary, "cycles", cycles, 20, unzip, md, input_name),
                          capture_output=True, text=True, timeout=600, env=env)
    assert proc.returncode == 0, f"{name}: exit {proc.returncode}\n{proc.stdout}{proc.stderr}"
    early, late = probes(proc.stdout, "rss_kib")
    heap_early, heap_late = probes(proc.stdout, "heap_bytes")
    print(f"{name}: resident {early} -> {late} KiB, heap in use {heap_early} -> {heap_late} B "
          f"after {cycles // 10} and {cycles} cycles")
    # measured: no byte of growth for any FMU. 90 % of the cycles lie between
    # the probes, so a bound of 1 KiB fails a leak of 8 bytes per cycle
    # (180 cycles of the plants: 1440 bytes)
    grown = heap_late - heap_early
    assert grown < 1024, f"{name}: heap in use grew by {grown} bytes over {cycles - cycles // 10} cycles"


def leak_summary(stderr):
    """valgrind's LEAK SUMMARY: bytes per kind ('definitely lost', 'indirectly
    lost', 'possibly lost', 'still reachable'); a kind not reported is 0."""
    kinds = ("definitely lost", "indirectly lost", "possibly lost", "still reachable")
    summary = dict.fromkeys(kinds, 0)
    for line in stderr.splitlines():
        for kind in kinds:
            if f"{kind}:" in line:
                summary[kind] = int(line.split(f"{kind}:")[1].split("bytes")[0].replace(",", "").strip())
    return summary


@pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind is not installed")
# valgrind runs the plant ~50x slower (76 s alone, minutes beside another
# worker): not a hang
@pytest.mark.timeout(900)
def test_life_cycles_under_valgrind_lose_nothing(lifecycle_binary, model):
    """No invalid access, no byte lost, and nothing kept per life cycle.

    The C host runs the cycles in its `leaks` mode, which leaves the library
    loaded at exit: the per-process interface cache (variable table,
    modelDescription text, some 76 kB for the autopilot, built once per
    loaded library) is then still reachable from the library's statics, and
    valgrind's count is exact and the same on every run. After a dlclose()
    the cache is unreachable, and how much of it valgrind counts as lost
    varies from run to run with what happens to still point at it (70534
    bytes lost after 20 cycles, 21994 after 40, in one run of three): a
    count that says nothing about the cycles. So: with N and with 2N cycles,
    nothing definitely, indirectly or possibly lost (a cycle that lost a block
    shows at any N), and what is still reachable at exit the same after 2N
    cycles as after N (what the library keeps does not grow per cycle)."""
    name, (unzip, md, input_name) = model
    cycles = int(os.environ.get("QUADROTOR_VALGRIND_CYCLES", "20"))
    if name == "QuadrotorLinear":
        # the plant's map parse plus a trim and a linearization per instance
        # under valgrind: half the cycles (a loss per cycle shows at any N)
        cycles = max(1, cycles // 2)
    summaries = []
    for n in (cycles, 2 * cycles):
        cmd = ["valgrind", "--leak-check=full", "--errors-for-leak-kinds=none", "--error-exitcode=3"] + \
            args_for(lifecycle_binary, "leaks", n, 20, unzip, md, input_name)
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
        assert proc.returncode == 0, f"{name}: valgrind exit {proc.returncode}\n{proc.stderr[-4000:]}"
        assert proc.stdout.rstrip().endswith("LIFECYCLE PASS")
        assert "ERROR SUMMARY: 0 errors" in proc.stderr, proc.stderr[-4000:]
        assert "LEAK SUMMARY" in proc.stderr or "All heap blocks were freed" in proc.stderr, proc.stderr[-4000:]
        summaries.append(leak_summary(proc.stderr))
    print(f"{name}: after {cycles} cycles {summaries[0]}, after {2 * cycles} {summaries[1]}")
    for n, s in zip((cycles, 2 * cycles), summaries):
        lost = {k: v for k, v in s.items() if k != "still reachable" and v}
        assert not lost, f"{name}: lost after {n} life cycles: {lost}"
    kept = [s["still reachable"] for s in summaries]
    assert kept[1] == kept[0], f"{name}: {kept[1] - kept[0]} bytes more kept after {2 * cycles} cycles than after {cycles}"
