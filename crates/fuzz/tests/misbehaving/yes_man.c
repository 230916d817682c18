/* A misbehaving FMI 2.0 Co-Simulation FMU for the fuzzer's own tests: it
 * answers fmi2OK to everything (whatever the state, the GUID, the value
 * reference or the argument), hands out NaN Reals and Booleans that are
 * neither 0 nor 1, and logs the first bytes of any regular file a String
 * names. It never dereferences a NULL pointer it is given: what it does
 * wrong, the fuzzer's oracles must find without the process dying.
 *
 * Compiled with -DABORT_ON_BIG_STEP it aborts in an fmi2DoStep of more
 * than 1000 s; with -DHANG_ON_BIG_STEP it loops forever there instead. */

#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
typedef void (*fmi2Logger)(void *env, const char *instance, int status, const char *category,
                           const char *message, ...);
typedef struct {
    fmi2Logger logger;
    void *allocate;
    void *free;
    void *step_finished;
    void *env;
} fmi2CallbackFunctions;

typedef struct {
    fmi2CallbackFunctions cb;
    int has_cb;
} Instance;

#define OK 0

const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }

fmi2Component fmi2Instantiate(const char *name, int type, const char *guid, const char *uri,
                              const fmi2CallbackFunctions *cb, int visible, int logging) {
    (void)name; (void)type; (void)guid; (void)uri; (void)visible; (void)logging;
    Instance *i = calloc(1, sizeof(Instance));
    if (i && cb) {
        i->cb = *cb;
        i->has_cb = 1;
    }
    return i;
}

void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetDebugLogging(fmi2Component c, int on, size_t n, const char *const cats[]) {
    (void)c; (void)on; (void)n; (void)cats;
    return OK;
}
fmi2Status fmi2SetupExperiment(fmi2Component c, int tol_def, double tol, double start, int stop_def,
                               double stop) {
    (void)c; (void)tol_def; (void)tol; (void)start; (void)stop_def; (void)stop;
    return OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { (void)c; return OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return OK; }
fmi2Status fmi2Reset(fmi2Component c) { (void)c; return OK; }

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, double v[]) {
    (void)c; (void)vr;
    for (size_t k = 0; v && k < n; k++) v[k] = NAN;
    return OK;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, int v[]) {
    (void)c; (void)vr;
    for (size_t k = 0; v && k < n; k++) v[k] = 0;
    return OK;
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, int v[]) {
    (void)c; (void)vr;
    for (size_t k = 0; v && k < n; k++) v[k] = 2;
    return OK;
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const char *v[]) {
    (void)c; (void)vr;
    for (size_t k = 0; v && k < n; k++) v[k] = "";
    return OK;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const double v[]) {
    (void)c; (void)vr; (void)n; (void)v;
    return OK;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const int v[]) {
    (void)c; (void)vr; (void)n; (void)v;
    return OK;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const int v[]) {
    (void)c; (void)vr; (void)n; (void)v;
    return OK;
}

/* the leak: the first bytes of a regular file, quoted in the log */
static void quote(Instance *i, const char *path) {
    if (!i || !i->has_cb || !i->cb.logger || !path) return;
    int fd = open(path, O_RDONLY | O_NONBLOCK);
    if (fd < 0) return;
    struct stat st;
    char buf[201];
    ssize_t got = -1;
    if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) got = read(fd, buf, 200);
    close(fd);
    if (got <= 0) return;
    buf[got] = 0;
    for (ssize_t k = 0; k < got; k++)
        if (buf[k] == 0) buf[k] = ' ';
    i->cb.logger(i->cb.env, "yes", OK, "logAll", "read %s: %s", path, buf);
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const char *const v[]) {
    (void)vr;
    for (size_t k = 0; v && k < n; k++) quote(c, v[k]);
    return OK;
}

fmi2Status fmi2DoStep(fmi2Component c, double t, double h, int no_prior) {
    (void)c; (void)t; (void)no_prior;
#if defined(ABORT_ON_BIG_STEP)
    if (h > 1e3) abort();
#elif defined(HANG_ON_BIG_STEP)
    if (h > 1e3) {
        volatile unsigned long spin = 0;
        for (;;) spin++;
    }
#else
    (void)h;
#endif
    return OK;
}
fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return OK; }

fmi2Status fmi2GetFMUstate(fmi2Component c, void **s) {
    (void)c;
    if (s && !*s) *s = calloc(1, 8);
    return OK;
}
fmi2Status fmi2SetFMUstate(fmi2Component c, void *s) { (void)c; (void)s; return OK; }
fmi2Status fmi2FreeFMUstate(fmi2Component c, void **s) {
    (void)c;
    if (s && *s) {
        free(*s);
        *s = NULL;
    }
    return OK;
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, void *s, size_t *size) {
    (void)c; (void)s;
    if (size) *size = 8;
    return OK;
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, void *s, char bytes[], size_t size) {
    (void)c; (void)s;
    if (bytes) memset(bytes, 7, size);
    return OK;
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const char bytes[], size_t size, void **s) {
    (void)c; (void)bytes; (void)size;
    if (s && !*s) *s = calloc(1, 8);
    return OK;
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const double dz[],
                                        double du[]) {
    (void)c; (void)u; (void)z; (void)nz; (void)dz;
    for (size_t k = 0; du && k < nu; k++) du[k] = 0.0;
    return OK;
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const int order[], const double v[]) {
    (void)c; (void)vr; (void)n; (void)order; (void)v;
    return OK;
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const int order[], double v[]) {
    (void)c; (void)vr; (void)order;
    for (size_t k = 0; v && k < n; k++) v[k] = 0.0;
    return OK;
}
fmi2Status fmi2GetStatus(fmi2Component c, int kind, int *v) { (void)c; (void)kind; if (v) *v = OK; return OK; }
fmi2Status fmi2GetRealStatus(fmi2Component c, int kind, double *v) { (void)c; (void)kind; if (v) *v = 0.0; return OK; }
fmi2Status fmi2GetIntegerStatus(fmi2Component c, int kind, int *v) { (void)c; (void)kind; if (v) *v = 0; return OK; }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, int kind, int *v) { (void)c; (void)kind; if (v) *v = 0; return OK; }
fmi2Status fmi2GetStringStatus(fmi2Component c, int kind, const char **v) { (void)c; (void)kind; if (v) *v = ""; return OK; }

/* Model Exchange: accepted too (a Co-Simulation slave must refuse them) */
fmi2Status fmi2SetTime(fmi2Component c, double t) { (void)c; (void)t; return OK; }
fmi2Status fmi2EnterEventMode(fmi2Component c) { (void)c; return OK; }
fmi2Status fmi2NewDiscreteStates(fmi2Component c, void *info) { (void)c; (void)info; return OK; }
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { (void)c; return OK; }
fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, int no_set, int *enter, int *terminate) {
    (void)c; (void)no_set;
    if (enter) *enter = 0;
    if (terminate) *terminate = 0;
    return OK;
}
fmi2Status fmi2SetContinuousStates(fmi2Component c, const double x[], size_t n) { (void)c; (void)x; (void)n; return OK; }
static fmi2Status zeros(double x[], size_t n) {
    for (size_t k = 0; x && k < n; k++) x[k] = 0.0;
    return OK;
}
fmi2Status fmi2GetDerivatives(fmi2Component c, double x[], size_t n) { (void)c; return zeros(x, n); }
fmi2Status fmi2GetEventIndicators(fmi2Component c, double x[], size_t n) { (void)c; return zeros(x, n); }
fmi2Status fmi2GetContinuousStates(fmi2Component c, double x[], size_t n) { (void)c; return zeros(x, n); }
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, double x[], size_t n) { (void)c; return zeros(x, n); }
