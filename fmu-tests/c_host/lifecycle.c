/*
 * lifecycle.c — memory and threads of one loaded FMU binary, from plain C.
 *
 * Compiled against the official FMI 2.0 headers (fmpy's c-code copies), it
 * dlopen()s one FMU's binaries/linux64/<id>.so and runs, on that one loaded
 * library (as libcosim and OMSimulator do for all instances of an FMU):
 *
 *   cycles N   N life cycles: instantiate -> setup -> initialization ->
 *              STEPS 1 ms steps -> get, serialize, deserialize and set the
 *              FMU state -> STEPS more steps -> reset -> re-initialize ->
 *              terminate -> free. Prints the resident set size (from
 *              /proc/self/statm) after cycle N/10 and after cycle N, so a
 *              test can see it stay flat; under valgrind it shows what leaks.
 *   leaks N    the N life cycles of `cycles`, the library left loaded at
 *              exit: what the FMU keeps for as long as it is loaded (its
 *              interface cache, built once per load) is still reachable
 *              then, so all that valgrind counts as lost is what the cycles
 *              lost. (After dlclose() the cache is unreachable, and how much
 *              of it valgrind counts as lost varies from run to run with
 *              what happens to still point at it.)
 *   threads T  T threads, each flying its own instance STEPS steps with a
 *              command offset of its own; the same T flights then run one
 *              after the other; every Real output of every flight must be
 *              bit-identical between the two (instances share nothing).
 *
 * usage: lifecycle MODE COUNT UNZIPDIR MODEL_ID GUID STEPS INPUT_VR OUTPUT_VRS
 *   INPUT_VR: value reference of a Real input to offset per thread, or
 *   "none" for an FMU without inputs (Manoeuvre.fmu: its flights are all
 *   alike, so only their bit-identity is checked);
 *   OUTPUT_VRS: comma-separated value references of the Real outputs to
 *   compare (the caller looks both up by name in modelDescription.xml).
 * Exit status 0 and a final "LIFECYCLE PASS" line on success.
 */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <malloc.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fmi2Functions.h"

static struct {
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2SetRealTYPE *SetReal;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2DoStepTYPE *DoStep;
} api;

static const char *model_id, *guid;
static char resource_uri[4200];
static int steps;
static unsigned input_vr;
static int has_input; /* INPUT_VR is not "none" */

#define MAX_VRS 512
static unsigned real_vrs[MAX_VRS];
static size_t n_real_vrs = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    (void)category;
    if (status < fmi2Warning) return; /* quiet: cycles make many instances */
    char buffer[2048];
    va_list args;
    va_start(args, message);
    vsnprintf(buffer, sizeof buffer, message ? message : "(null)", args);
    va_end(args);
    fprintf(stderr, "[FMU log] %s status %d: %s\n", instanceName ? instanceName : "(null)", (int)status,
            buffer);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static void fail(const char *what) {
    printf("FAIL: %s\n", what);
    fflush(stdout);
    exit(1);
}

#define CHECK(call, what)                                                                          \
    do {                                                                                           \
        if ((call) != fmi2OK) fail(what);                                                          \
    } while (0)

static void *bind(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) fail(name);
    return f;
}

static long rss_kib(void) {
    long pages = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f) return -1;
    if (fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = -1;
    fclose(f);
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

static fmi2Component new_instance(const char *name) {
    fmi2Component c = api.Instantiate(name, fmi2CoSimulation, guid, resource_uri, &callbacks, fmi2False,
                                      fmi2False);
    if (!c) fail("fmi2Instantiate returned NULL");
    return c;
}

static void initialize(fmi2Component c) {
    CHECK(api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
    CHECK(api.EnterInitializationMode(c), "fmi2EnterInitializationMode");
    CHECK(api.ExitInitializationMode(c), "fmi2ExitInitializationMode");
}

static void fly(fmi2Component c, int from, int n) {
    for (int k = from; k < from + n; k++) CHECK(api.DoStep(c, k * 1e-3, 1e-3, fmi2True), "fmi2DoStep");
}

/* The Real outputs to compare, from a comma-separated list of value
 * references (the caller reads them from modelDescription.xml). */
static void parse_vrs(const char *list) {
    const char *p = list;
    while (*p && n_real_vrs < MAX_VRS) {
        char *end;
        unsigned long vr = strtoul(p, &end, 10);
        if (end == p) fail("OUTPUT_VRS must be a comma-separated list of numbers");
        real_vrs[n_real_vrs++] = (unsigned)vr;
        p = *end == ',' ? end + 1 : end;
    }
    if (n_real_vrs == 0) fail("no output value reference given");
}

static void read_all(fmi2Component c, double *out) {
    CHECK(api.GetReal(c, real_vrs, n_real_vrs, out), "fmi2GetReal");
}

static void one_cycle(int i) {
    char name[64];
    snprintf(name, sizeof name, "cycle%d", i);
    fmi2Component c = new_instance(name);
    initialize(c);
    fly(c, 0, steps);
    fmi2FMUstate s = NULL, s2 = NULL;
    CHECK(api.GetFMUstate(c, &s), "fmi2GetFMUstate");
    size_t size = 0;
    CHECK(api.SerializedFMUstateSize(c, s, &size), "fmi2SerializedFMUstateSize");
    fmi2Byte *bytes = malloc(size);
    if (!bytes) fail("malloc");
    CHECK(api.SerializeFMUstate(c, s, bytes, size), "fmi2SerializeFMUstate");
    CHECK(api.DeSerializeFMUstate(c, bytes, size, &s2), "fmi2DeSerializeFMUstate");
    free(bytes);
    CHECK(api.SetFMUstate(c, s2), "fmi2SetFMUstate");
    CHECK(api.FreeFMUstate(c, &s), "fmi2FreeFMUstate");
    CHECK(api.FreeFMUstate(c, &s2), "fmi2FreeFMUstate");
    fly(c, steps, steps);
    CHECK(api.Reset(c), "fmi2Reset");
    initialize(c);
    fly(c, 0, 1);
    CHECK(api.Terminate(c), "fmi2Terminate");
    api.FreeInstance(c);
}

typedef struct {
    int index;
    double *outputs; /* n_real_vrs values after the flight */
} Flight;

static void *run_flight(void *arg) {
    Flight *f = arg;
    char name[64];
    snprintf(name, sizeof name, "thread%d", f->index);
    fmi2Component c = new_instance(name);
    CHECK(api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
    CHECK(api.EnterInitializationMode(c), "fmi2EnterInitializationMode");
    CHECK(api.ExitInitializationMode(c), "fmi2ExitInitializationMode");
    if (has_input) {
        double x;
        CHECK(api.GetReal(c, &input_vr, 1, &x), "fmi2GetReal (input)");
        x += 0.5 * f->index; /* each flight its own: instances must not mix */
        CHECK(api.SetReal(c, &input_vr, 1, &x), "fmi2SetReal (input)");
    }
    fly(c, 0, steps);
    read_all(c, f->outputs);
    api.FreeInstance(c);
    return NULL;
}

int main(int argc, char **argv) {
    if (argc != 9) {
        fprintf(stderr, "usage: %s cycles|leaks|threads COUNT UNZIPDIR MODEL_ID GUID STEPS INPUT_VR OUTPUT_VRS\n",
                argv[0]);
        return 2;
    }
    const char *mode = argv[1];
    int count = atoi(argv[2]);
    const char *dir = argv[3];
    model_id = argv[4];
    guid = argv[5];
    steps = atoi(argv[6]);
    has_input = strcmp(argv[7], "none") != 0;
    input_vr = has_input ? (unsigned)strtoul(argv[7], NULL, 10) : 0;
    parse_vrs(argv[8]);
    snprintf(resource_uri, sizeof resource_uri, "file://%s/resources", dir);
    char so[4200];
    snprintf(so, sizeof so, "%s/binaries/linux64/%s.so", dir, model_id);
    void *lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!lib) fail(dlerror());
    api.Instantiate = (fmi2InstantiateTYPE *)bind(lib, "fmi2Instantiate");
    api.FreeInstance = (fmi2FreeInstanceTYPE *)bind(lib, "fmi2FreeInstance");
    api.SetupExperiment = (fmi2SetupExperimentTYPE *)bind(lib, "fmi2SetupExperiment");
    api.EnterInitializationMode = (fmi2EnterInitializationModeTYPE *)bind(lib, "fmi2EnterInitializationMode");
    api.ExitInitializationMode = (fmi2ExitInitializationModeTYPE *)bind(lib, "fmi2ExitInitializationMode");
    api.Terminate = (fmi2TerminateTYPE *)bind(lib, "fmi2Terminate");
    api.Reset = (fmi2ResetTYPE *)bind(lib, "fmi2Reset");
    api.GetReal = (fmi2GetRealTYPE *)bind(lib, "fmi2GetReal");
    api.SetReal = (fmi2SetRealTYPE *)bind(lib, "fmi2SetReal");
    api.GetFMUstate = (fmi2GetFMUstateTYPE *)bind(lib, "fmi2GetFMUstate");
    api.SetFMUstate = (fmi2SetFMUstateTYPE *)bind(lib, "fmi2SetFMUstate");
    api.FreeFMUstate = (fmi2FreeFMUstateTYPE *)bind(lib, "fmi2FreeFMUstate");
    api.SerializedFMUstateSize = (fmi2SerializedFMUstateSizeTYPE *)bind(lib, "fmi2SerializedFMUstateSize");
    api.SerializeFMUstate = (fmi2SerializeFMUstateTYPE *)bind(lib, "fmi2SerializeFMUstate");
    api.DeSerializeFMUstate = (fmi2DeSerializeFMUstateTYPE *)bind(lib, "fmi2DeSerializeFMUstate");
    api.DoStep = (fmi2DoStepTYPE *)bind(lib, "fmi2DoStep");

    int keep_loaded = strcmp(mode, "leaks") == 0;
    if (strcmp(mode, "cycles") == 0 || keep_loaded) {
        int probe = count / 10 > 0 ? count / 10 : 1;
        for (int i = 1; i <= count; i++) {
            one_cycle(i);
            if (i == probe) {
                printf("rss_kib after %d cycles: %ld\n", i, rss_kib());
                printf("heap_bytes after %d cycles: %zu\n", i, mallinfo2().uordblks);
            }
        }
        printf("rss_kib after %d cycles: %ld\n", count, rss_kib());
        printf("heap_bytes after %d cycles: %zu\n", count, mallinfo2().uordblks);
    } else if (strcmp(mode, "threads") == 0) {
        Flight *parallel = calloc((size_t)count, sizeof *parallel);
        Flight *serial = calloc((size_t)count, sizeof *serial);
        pthread_t *tid = calloc((size_t)count, sizeof *tid);
        if (!parallel || !serial || !tid) fail("calloc");
        for (int i = 0; i < count; i++) {
            parallel[i] = (Flight){i, calloc(n_real_vrs, sizeof(double))};
            serial[i] = (Flight){i, calloc(n_real_vrs, sizeof(double))};
        }
        for (int i = 0; i < count; i++) pthread_create(&tid[i], NULL, run_flight, &parallel[i]);
        for (int i = 0; i < count; i++) pthread_join(tid[i], NULL);
        for (int i = 0; i < count; i++) run_flight(&serial[i]);
        int differing = 0;
        for (int i = 0; i < count; i++)
            if (memcmp(parallel[i].outputs, serial[i].outputs, n_real_vrs * sizeof(double)) != 0) differing++;
        /* and the flights differ from each other (the offsets took effect) */
        if (has_input && count > 1 && memcmp(parallel[0].outputs, parallel[1].outputs, n_real_vrs * sizeof(double)) == 0)
            fail("two flights with different inputs gave the same outputs");
        printf("%d threads x %d steps, %zu Real outputs each: %d flights differ from their sequential run\n",
               count, steps, n_real_vrs, differing);
        if (differing) fail("parallel flights are not bit-identical to the sequential ones");
        for (int i = 0; i < count; i++) {
            free(parallel[i].outputs);
            free(serial[i].outputs);
        }
        free(parallel);
        free(serial);
        free(tid);
    } else {
        fail("mode must be cycles, leaks or threads");
    }
    if (!keep_loaded) dlclose(lib);
    printf("LIFECYCLE PASS\n");
    return 0;
}
