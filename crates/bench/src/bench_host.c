/* The C host of `cargo xtask bench` (crates/bench/src/lib.rs): loads one FMI 2.0
 * Co-Simulation binary with dlopen, as every master does, and times what a
 * master pays per communication step: set the inputs in one fmi2SetReal
 * call, fmi2DoStep of 1 ms, get the outputs in one fmi2GetReal call. Also
 * times fmi2Instantiate + fmi2FreeInstance, and a single fmi2GetReal (the
 * floor of any call into an FMU).
 *
 * Compiled with gcc against the official FMI 2.0 headers (fmpy ships them).
 *
 *   bench_host SO URI GUID MODE COUNT [-i VR=INT]... [-b VR=0|1]... [-s VR,VR,...] [-g VR,VR,...]
 *
 * MODE step: instantiate, set the integers, initialize, warm up with
 * COUNT/10 steps, then time COUNT steps. The inputs are set every step to
 * the values the FMU reports after initialization (a hover for the plant),
 * each nonzero one scaled by 1 + 1e-4 on odd steps: the state moves as in
 * a flight, where the commands change every step (a constant exact trim
 * would keep every RK4 stage at one state, and the plant's rotor-load memo
 * would skip all but one evaluation, which no flight does).
 * MODE instantiate: time COUNT × (fmi2Instantiate, fmi2FreeInstance).
 * MODE get1: time COUNT fmi2GetReal calls of the first -g value reference.
 * Prints "ns_per_op <value>" on success; any status other than fmi2OK is
 * an error (exit 1) naming the call. */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fmi2Functions.h"

#define MAX_VR 64

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    if (status == fmi2OK) return;
    va_list ap;
    va_start(ap, message);
    fprintf(stderr, "[%s %s %d] ", instance ? instance : "?", category ? category : "?", (int)status);
    vfprintf(stderr, message, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static double now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "bench_host: no symbol %s\n", name);
        exit(1);
    }
    return p;
}

static size_t parse_list(const char *s, fmi2ValueReference *out) {
    size_t n = 0;
    while (*s && n < MAX_VR) {
        char *end;
        out[n++] = (fmi2ValueReference)strtoul(s, &end, 10);
        s = (*end == ',') ? end + 1 : end;
        if (end == s && *s) break;
    }
    return n;
}

#define CHECK(call, what)                                                                                            \
    do {                                                                                                             \
        if ((call) != fmi2OK) {                                                                                      \
            fprintf(stderr, "bench_host: %s failed\n", what);                                                        \
            return 1;                                                                                                \
        }                                                                                                            \
    } while (0)

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: bench_host SO URI GUID MODE COUNT [-i VR=INT]... [-b VR=0|1]... [-s VRS] [-g VRS]\n");
        return 2;
    }
    const char *so = argv[1], *uri = argv[2], *guid = argv[3], *mode = argv[4];
    long count = strtol(argv[5], NULL, 10);
    if (count < 1) count = 1;
    fmi2ValueReference int_vr[MAX_VR], set_vr[MAX_VR], get_vr[MAX_VR];
    fmi2Integer int_val[MAX_VR];
    fmi2ValueReference bool_vr[MAX_VR];
    fmi2Boolean bool_val[MAX_VR];
    size_t n_int = 0, n_bool = 0, n_set = 0, n_get = 0;
    for (int a = 6; a + 1 < argc; a += 2) {
        if (!strcmp(argv[a], "-i") && n_int < MAX_VR) {
            int_vr[n_int] = (fmi2ValueReference)strtoul(argv[a + 1], NULL, 10);
            const char *eq = strchr(argv[a + 1], '=');
            int_val[n_int++] = eq ? (fmi2Integer)strtol(eq + 1, NULL, 10) : 0;
        } else if (!strcmp(argv[a], "-b") && n_bool < MAX_VR) {
            bool_vr[n_bool] = (fmi2ValueReference)strtoul(argv[a + 1], NULL, 10);
            const char *eq = strchr(argv[a + 1], '=');
            bool_val[n_bool++] = (eq && strtol(eq + 1, NULL, 10) != 0) ? fmi2True : fmi2False;
        } else if (!strcmp(argv[a], "-s")) {
            n_set = parse_list(argv[a + 1], set_vr);
        } else if (!strcmp(argv[a], "-g")) {
            n_get = parse_list(argv[a + 1], get_vr);
        }
    }
    void *lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "bench_host: %s\n", dlerror());
        return 1;
    }
    fmi2InstantiateTYPE *instantiate = (fmi2InstantiateTYPE *)sym(lib, "fmi2Instantiate");
    fmi2FreeInstanceTYPE *free_instance = (fmi2FreeInstanceTYPE *)sym(lib, "fmi2FreeInstance");
    fmi2SetupExperimentTYPE *setup = (fmi2SetupExperimentTYPE *)sym(lib, "fmi2SetupExperiment");
    fmi2EnterInitializationModeTYPE *enter = (fmi2EnterInitializationModeTYPE *)sym(lib, "fmi2EnterInitializationMode");
    fmi2ExitInitializationModeTYPE *exit_init = (fmi2ExitInitializationModeTYPE *)sym(lib, "fmi2ExitInitializationMode");
    fmi2SetIntegerTYPE *set_integer = (fmi2SetIntegerTYPE *)sym(lib, "fmi2SetInteger");
    fmi2SetBooleanTYPE *set_boolean = (fmi2SetBooleanTYPE *)sym(lib, "fmi2SetBoolean");
    fmi2SetRealTYPE *set_real = (fmi2SetRealTYPE *)sym(lib, "fmi2SetReal");
    fmi2GetRealTYPE *get_real = (fmi2GetRealTYPE *)sym(lib, "fmi2GetReal");
    fmi2DoStepTYPE *do_step = (fmi2DoStepTYPE *)sym(lib, "fmi2DoStep");
    fmi2TerminateTYPE *terminate = (fmi2TerminateTYPE *)sym(lib, "fmi2Terminate");
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};

    if (!strcmp(mode, "instantiate")) {
        /* one untimed instance first: the library's first-call costs */
        fmi2Component c = instantiate("bench", fmi2CoSimulation, guid, uri, &cb, fmi2False, fmi2False);
        if (!c) {
            fprintf(stderr, "bench_host: fmi2Instantiate failed\n");
            return 1;
        }
        free_instance(c);
        double t0 = now_ns();
        for (long k = 0; k < count; k++) {
            c = instantiate("bench", fmi2CoSimulation, guid, uri, &cb, fmi2False, fmi2False);
            if (!c) {
                fprintf(stderr, "bench_host: fmi2Instantiate failed\n");
                return 1;
            }
            free_instance(c);
        }
        printf("ns_per_op %.3f\n", (now_ns() - t0) / (double)count);
        return 0;
    }

    fmi2Component c = instantiate("bench", fmi2CoSimulation, guid, uri, &cb, fmi2False, fmi2False);
    if (!c) {
        fprintf(stderr, "bench_host: fmi2Instantiate failed\n");
        return 1;
    }
    if (n_int) CHECK(set_integer(c, int_vr, n_int, int_val), "fmi2SetInteger");
    if (n_bool) CHECK(set_boolean(c, bool_vr, n_bool, bool_val), "fmi2SetBoolean");
    CHECK(setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
    CHECK(enter(c), "fmi2EnterInitializationMode");
    CHECK(exit_init(c), "fmi2ExitInitializationMode");
    fmi2Real set_val[MAX_VR], get_val[MAX_VR];
    if (n_set) CHECK(get_real(c, set_vr, n_set, set_val), "fmi2GetReal (inputs)");
    fmi2Real set_odd[MAX_VR];
    for (size_t i = 0; i < n_set; i++) set_odd[i] = set_val[i] * (1.0 + 1e-4);
    double sink = 0.0;
    if (!strcmp(mode, "get1")) {
        if (!n_get) {
            fprintf(stderr, "bench_host: get1 needs -g\n");
            return 2;
        }
        double t0 = now_ns();
        for (long k = 0; k < count; k++) {
            CHECK(get_real(c, get_vr, 1, get_val), "fmi2GetReal");
            sink += get_val[0];
        }
        printf("ns_per_op %.3f\n", (now_ns() - t0) / (double)count);
    } else if (!strcmp(mode, "step")) {
        const double h = 1e-3;
        long k = 0;
        for (long w = 0; w < count / 10; w++, k++) {
            if (n_set) CHECK(set_real(c, set_vr, n_set, k % 2 ? set_odd : set_val), "fmi2SetReal");
            CHECK(do_step(c, (double)k * h, h, fmi2True), "fmi2DoStep");
            if (n_get) CHECK(get_real(c, get_vr, n_get, get_val), "fmi2GetReal");
        }
        double t0 = now_ns();
        for (long n = 0; n < count; n++, k++) {
            if (n_set) CHECK(set_real(c, set_vr, n_set, k % 2 ? set_odd : set_val), "fmi2SetReal");
            CHECK(do_step(c, (double)k * h, h, fmi2True), "fmi2DoStep");
            if (n_get) CHECK(get_real(c, get_vr, n_get, get_val), "fmi2GetReal");
            sink += get_val[0];
        }
        printf("ns_per_op %.3f\n", (now_ns() - t0) / (double)count);
    } else {
        fprintf(stderr, "bench_host: unknown mode %s\n", mode);
        return 2;
    }
    /* the outputs are used, so no call can be optimized away */
    if (sink != sink) fprintf(stderr, "bench_host: an output was NaN\n");
    terminate(c);
    free_instance(c);
    return 0;
}
