/*
 * hover.c — a plain C FMI 2.0 Co-Simulation host for Quadrotor.fmu.
 *
 * Compiled against the official FMI 2.0 headers (the copies fmpy ships in
 * <fmpy>/c-code), it proves that the exported C ABI matches the standard
 * without any Python in between:
 *
 *   1. dlopen()s <unzipdir>/binaries/linux64/Quadrotor.so and resolves, with
 *      dlsym(), every fmi2* function the header declares: the 25 common and 9
 *      Co-Simulation functions are required, the 10 Model-Exchange-only ones
 *      are reported (a Co-Simulation-only FMU need not export them);
 *   2. instantiates with a real variadic logger, the percent-encoded
 *      file:// URI of <unzipdir>/resources and the GUID given on argv;
 *   3. setupExperiment / enterInitializationMode / sets z0 = -50 (and round
 *      trips the Integer, Boolean and String parameters through Get/Set) /
 *      exitInitializationMode;
 *   4. 10 s of 1 ms doSteps, then checks altitude within 1 mm of 50 m and a
 *      level attitude (the FMU's omega_cmd start values are the hover speed);
 *   5. get/set/serialize/deserialize/free an FMU state, terminate, reset;
 *   6. re-initialises and calls each remaining fmi2* function (Model Exchange
 *      ones must return fmi2Error on this Co-Simulation instance), frees the
 *      instance, dlclose.
 *
 * usage: hover UNZIPDIR GUID z0=VR altitude=VR phi=VR theta=VR
 *              rotor_model=VR six_component_loads=VR loadmap_file=VR
 *              [model=MODEL_IDENTIFIER]
 * (value references are looked up by name from modelDescription.xml by the
 * caller; the model identifier is Quadrotor unless given: QuadrotorLinear
 * has the same variables and flies the same hover). Exit status 0 and a final "HOVER PASS" line on success.
 */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

/* ---------------------------------------------------------------- symbols */

typedef struct {
    const char *name;
    int required; /* 1: common or Co-Simulation, 0: Model Exchange only */
    void (*fn)(void);
} Symbol;

static Symbol symbols[] = {
    /* common (25) */
    {"fmi2GetTypesPlatform", 1, NULL}, {"fmi2GetVersion", 1, NULL},
    {"fmi2SetDebugLogging", 1, NULL}, {"fmi2Instantiate", 1, NULL},
    {"fmi2FreeInstance", 1, NULL}, {"fmi2SetupExperiment", 1, NULL},
    {"fmi2EnterInitializationMode", 1, NULL}, {"fmi2ExitInitializationMode", 1, NULL},
    {"fmi2Terminate", 1, NULL}, {"fmi2Reset", 1, NULL},
    {"fmi2GetReal", 1, NULL}, {"fmi2GetInteger", 1, NULL},
    {"fmi2GetBoolean", 1, NULL}, {"fmi2GetString", 1, NULL},
    {"fmi2SetReal", 1, NULL}, {"fmi2SetInteger", 1, NULL},
    {"fmi2SetBoolean", 1, NULL}, {"fmi2SetString", 1, NULL},
    {"fmi2GetFMUstate", 1, NULL}, {"fmi2SetFMUstate", 1, NULL},
    {"fmi2FreeFMUstate", 1, NULL}, {"fmi2SerializedFMUstateSize", 1, NULL},
    {"fmi2SerializeFMUstate", 1, NULL}, {"fmi2DeSerializeFMUstate", 1, NULL},
    {"fmi2GetDirectionalDerivative", 1, NULL},
    /* Co-Simulation (9) */
    {"fmi2SetRealInputDerivatives", 1, NULL}, {"fmi2GetRealOutputDerivatives", 1, NULL},
    {"fmi2DoStep", 1, NULL}, {"fmi2CancelStep", 1, NULL},
    {"fmi2GetStatus", 1, NULL}, {"fmi2GetRealStatus", 1, NULL},
    {"fmi2GetIntegerStatus", 1, NULL}, {"fmi2GetBooleanStatus", 1, NULL},
    {"fmi2GetStringStatus", 1, NULL},
    /* Model Exchange only (10) */
    {"fmi2EnterEventMode", 0, NULL}, {"fmi2NewDiscreteStates", 0, NULL},
    {"fmi2EnterContinuousTimeMode", 0, NULL}, {"fmi2CompletedIntegratorStep", 0, NULL},
    {"fmi2SetTime", 0, NULL}, {"fmi2SetContinuousStates", 0, NULL},
    {"fmi2GetDerivatives", 0, NULL}, {"fmi2GetEventIndicators", 0, NULL},
    {"fmi2GetContinuousStates", 0, NULL}, {"fmi2GetNominalsOfContinuousStates", 0, NULL},
};
#define N_SYMBOLS (sizeof symbols / sizeof symbols[0])

/* Typed pointers to the functions this host calls. The TYPE typedefs come
 * from the official fmi2FunctionTypes.h, so a mismatch between how we call
 * and how the standard declares would not compile. */
static struct {
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2GetVersionTYPE *GetVersion;
    fmi2SetDebugLoggingTYPE *SetDebugLogging;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2GetBooleanTYPE *GetBoolean;
    fmi2GetStringTYPE *GetString;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2SetStringTYPE *SetString;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2DoStepTYPE *DoStep;
} api;

static void (*lookup(const char *name))(void) {
    for (size_t i = 0; i < N_SYMBOLS; i++)
        if (strcmp(symbols[i].name, name) == 0) return symbols[i].fn;
    return NULL;
}

/* Converting between function pointer types is defined in C, so the
 * generic void(*)(void) from the table is cast to the official TYPE. */
#define BIND(field, TYPE, name) (api.field = (TYPE *)lookup(name))

/* ----------------------------------------------------------------- logger */

static int n_error_messages = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    static const char *labels[] = {"OK", "Warning", "Discard", "Error", "Fatal", "Pending"};
    char buffer[4096];
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(buffer, sizeof buffer, message ? message : "(null)", args);
    va_end(args);
    if (status >= fmi2Error) n_error_messages++;
    printf("[FMU log] %s [%s] %s: %s\n", instanceName ? instanceName : "(null)",
           (unsigned)status <= fmi2Pending ? labels[status] : "?", category ? category : "(null)",
           buffer);
    fflush(stdout);
}

/* ------------------------------------------------------------------ util */

static int failures = 0;

#define CHECK_STATUS(call)                                                          \
    do {                                                                            \
        fmi2Status s_ = (call);                                                     \
        if (s_ != fmi2OK) {                                                         \
            printf("FAIL: %s returned status %d (line %d)\n", #call, (int)s_, __LINE__); \
            failures++;                                                             \
            goto cleanup;                                                           \
        }                                                                           \
    } while (0)

/* file:// URI of an absolute path, percent-encoding every byte that is not
 * an RFC 3986 unreserved character or '/' (spaces, non-ASCII UTF-8 ...). */
static char *file_uri(const char *path) {
    static const char hex[] = "0123456789ABCDEF";
    size_t n = strlen(path);
    char *uri = malloc(8 + 3 * n + 1);
    char *o;
    if (!uri) return NULL;
    strcpy(uri, "file://");
    o = uri + 7;
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)path[i];
        if ((ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
            ch == '-' || ch == '.' || ch == '_' || ch == '~' || ch == '/') {
            *o++ = (char)ch;
        } else {
            *o++ = '%';
            *o++ = hex[ch >> 4];
            *o++ = hex[ch & 15];
        }
    }
    *o = '\0';
    return uri;
}

static int vr_arg(int argc, char **argv, const char *name, fmi2ValueReference *vr) {
    size_t len = strlen(name);
    for (int i = 3; i < argc; i++) {
        if (strncmp(argv[i], name, len) == 0 && argv[i][len] == '=') {
            char *end;
            unsigned long v = strtoul(argv[i] + len + 1, &end, 10);
            if (*end != '\0') break;
            *vr = (fmi2ValueReference)v;
            return 1;
        }
    }
    fprintf(stderr, "missing or malformed argument %s=VR\n", name);
    return 0;
}

/* ----------------------------------------------------------------- probe */

/* Calls every fmi2* function the hover does not need, on an initialised
 * Co-Simulation instance: the 10 Model-Exchange functions (illegal for a
 * Co-Simulation instance: they must return fmi2Error), and the optional
 * Co-Simulation functions this FMU declares unsupported
 * (providesDirectionalDerivative, canInterpolateInputs,
 * maxOutputDerivativeOrder, canRunAsynchronuously all false) plus the status
 * inquiries, whose status is only reported. Each call gets a freshly reset
 * and re-initialised instance. Nothing may crash. Returns the number of
 * failures. */
static const char *status_name(fmi2Status s) {
    static const char *labels[] = {"fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"};
    return (unsigned)s <= fmi2Pending ? labels[s] : "(illegal status)";
}

/* Back to a healthy, initialised step-mode instance (an fmi2Error from the
 * previous probe moved it to the Error state, from which fmi2Reset is legal) */
static int fresh(fmi2Component c) {
    return api.Reset(c) == fmi2OK && api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK &&
           api.EnterInitializationMode(c) == fmi2OK && api.ExitInitializationMode(c) == fmi2OK &&
           api.DoStep(c, 0.0, 0.001, fmi2True) == fmi2OK;
}

#define PROBE(TYPE, name, ...)                                                        \
    do {                                                                              \
        TYPE *f_ = (TYPE *)lookup(name);                                              \
        if (f_) {                                                                     \
            if (!fresh(c)) {                                                          \
                printf("FAIL: could not reset and re-initialise before %s\n", name);  \
                return fails + 1;                                                     \
            }                                                                         \
            fmi2Status s_ = f_(__VA_ARGS__);                                          \
            printf("probe: %-34s -> %s\n", name, status_name(s_));                    \
            if (must_fail && s_ < fmi2Error) {                                        \
                printf("FAIL: %s on a Co-Simulation instance returned %s, not an error\n", \
                       name, status_name(s_));                                        \
                fails++;                                                              \
            }                                                                         \
        }                                                                             \
    } while (0)

static int probe(fmi2Component c, fmi2ValueReference vr_out, fmi2ValueReference vr_in) {
    int fails = 0, must_fail;
    fmi2Real x[4] = {0}, dv = 1.0, out = 0.0, r = 0.0;
    fmi2Integer order = 1, i = 0;
    fmi2Boolean enter_event = fmi2False, terminate = fmi2False, b = fmi2False;
    fmi2EventInfo info;
    fmi2Status st = fmi2OK;
    fmi2String str = NULL;
    memset(&info, 0, sizeof info);

    must_fail = 0; /* optional Co-Simulation features and status inquiries: report */
    PROBE(fmi2GetDirectionalDerivativeTYPE, "fmi2GetDirectionalDerivative", c, &vr_out, 1, &vr_in, 1, &dv, &out);
    PROBE(fmi2SetRealInputDerivativesTYPE, "fmi2SetRealInputDerivatives", c, &vr_in, 1, &order, &dv);
    PROBE(fmi2GetRealOutputDerivativesTYPE, "fmi2GetRealOutputDerivatives", c, &vr_out, 1, &order, &out);
    PROBE(fmi2GetStatusTYPE, "fmi2GetStatus", c, fmi2DoStepStatus, &st);
    PROBE(fmi2GetRealStatusTYPE, "fmi2GetRealStatus", c, fmi2LastSuccessfulTime, &r);
    PROBE(fmi2GetIntegerStatusTYPE, "fmi2GetIntegerStatus", c, fmi2DoStepStatus, &i);
    PROBE(fmi2GetBooleanStatusTYPE, "fmi2GetBooleanStatus", c, fmi2Terminated, &b);
    PROBE(fmi2GetStringStatusTYPE, "fmi2GetStringStatus", c, fmi2PendingStatus, &str);
    PROBE(fmi2CancelStepTYPE, "fmi2CancelStep", c);
    must_fail = 1; /* Model Exchange only */
    PROBE(fmi2EnterEventModeTYPE, "fmi2EnterEventMode", c);
    PROBE(fmi2NewDiscreteStatesTYPE, "fmi2NewDiscreteStates", c, &info);
    PROBE(fmi2EnterContinuousTimeModeTYPE, "fmi2EnterContinuousTimeMode", c);
    PROBE(fmi2CompletedIntegratorStepTYPE, "fmi2CompletedIntegratorStep", c, fmi2True, &enter_event, &terminate);
    PROBE(fmi2SetTimeTYPE, "fmi2SetTime", c, 0.0);
    PROBE(fmi2SetContinuousStatesTYPE, "fmi2SetContinuousStates", c, x, 1);
    PROBE(fmi2GetDerivativesTYPE, "fmi2GetDerivatives", c, x, 1);
    PROBE(fmi2GetEventIndicatorsTYPE, "fmi2GetEventIndicators", c, x, 1);
    PROBE(fmi2GetContinuousStatesTYPE, "fmi2GetContinuousStates", c, x, 1);
    PROBE(fmi2GetNominalsOfContinuousStatesTYPE, "fmi2GetNominalsOfContinuousStates", c, x, 1);

    return fails;
}

/* ------------------------------------------------------------------ main */

int main(int argc, char **argv) {
    fmi2ValueReference vr_z0, vr_alt, vr_phi, vr_theta, vr_rotor_model, vr_six, vr_loadmap;
    char so_path[4096], res_path[4096];
    char *uri = NULL;
    void *lib = NULL;
    fmi2Component c = NULL;
    fmi2FMUstate state = NULL, state2 = NULL;
    fmi2Byte *serialized = NULL;
    int missing_required = 0, missing_me = 0;
    const fmi2Real h = 0.001;
    const int n_steps = 10000;

    if (argc < 3) {
        fprintf(stderr, "usage: %s UNZIPDIR GUID name=VR ...\n", argv[0]);
        return 2;
    }
    if (!vr_arg(argc, argv, "z0", &vr_z0) || !vr_arg(argc, argv, "altitude", &vr_alt) ||
        !vr_arg(argc, argv, "phi", &vr_phi) || !vr_arg(argc, argv, "theta", &vr_theta) ||
        !vr_arg(argc, argv, "rotor_model", &vr_rotor_model) ||
        !vr_arg(argc, argv, "six_component_loads", &vr_six) ||
        !vr_arg(argc, argv, "loadmap_file", &vr_loadmap))
        return 2;

    const char *model = "Quadrotor";
    for (int i = 3; i < argc; i++)
        if (strncmp(argv[i], "model=", 6) == 0) model = argv[i] + 6;
    snprintf(so_path, sizeof so_path, "%s/binaries/linux64/%s.so", argv[1], model);
    snprintf(res_path, sizeof res_path, "%s/resources", argv[1]);
    uri = file_uri(res_path);
    if (!uri) return 2;

    /* 1. load and resolve every symbol */
    lib = dlopen(so_path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        printf("FAIL: dlopen(%s): %s\n", so_path, dlerror());
        free(uri);
        return 1;
    }
    for (size_t i = 0; i < N_SYMBOLS; i++) {
        void *p = dlsym(lib, symbols[i].name);
        if (p) {
            /* dlsym's void* copied into a function pointer with memcpy: the
             * POSIX idiom that avoids an object-to-function pointer cast */
            memcpy(&symbols[i].fn, &p, sizeof p);
        } else if (symbols[i].required) {
            printf("FAIL: required symbol %s is not exported\n", symbols[i].name);
            missing_required++;
        } else {
            printf("note: Model-Exchange-only symbol %s is not exported\n", symbols[i].name);
            missing_me++;
        }
    }
    printf("resolved %zu of %zu fmi2* symbols (%d required missing, %d ME-only missing)\n",
           N_SYMBOLS - (size_t)missing_required - (size_t)missing_me, N_SYMBOLS, missing_required,
           missing_me);
    if (missing_required) {
        failures++;
        goto cleanup;
    }
    BIND(GetTypesPlatform, fmi2GetTypesPlatformTYPE, "fmi2GetTypesPlatform");
    BIND(GetVersion, fmi2GetVersionTYPE, "fmi2GetVersion");
    BIND(SetDebugLogging, fmi2SetDebugLoggingTYPE, "fmi2SetDebugLogging");
    BIND(Instantiate, fmi2InstantiateTYPE, "fmi2Instantiate");
    BIND(FreeInstance, fmi2FreeInstanceTYPE, "fmi2FreeInstance");
    BIND(SetupExperiment, fmi2SetupExperimentTYPE, "fmi2SetupExperiment");
    BIND(EnterInitializationMode, fmi2EnterInitializationModeTYPE, "fmi2EnterInitializationMode");
    BIND(ExitInitializationMode, fmi2ExitInitializationModeTYPE, "fmi2ExitInitializationMode");
    BIND(Terminate, fmi2TerminateTYPE, "fmi2Terminate");
    BIND(Reset, fmi2ResetTYPE, "fmi2Reset");
    BIND(GetReal, fmi2GetRealTYPE, "fmi2GetReal");
    BIND(GetInteger, fmi2GetIntegerTYPE, "fmi2GetInteger");
    BIND(GetBoolean, fmi2GetBooleanTYPE, "fmi2GetBoolean");
    BIND(GetString, fmi2GetStringTYPE, "fmi2GetString");
    BIND(SetReal, fmi2SetRealTYPE, "fmi2SetReal");
    BIND(SetInteger, fmi2SetIntegerTYPE, "fmi2SetInteger");
    BIND(SetBoolean, fmi2SetBooleanTYPE, "fmi2SetBoolean");
    BIND(SetString, fmi2SetStringTYPE, "fmi2SetString");
    BIND(GetFMUstate, fmi2GetFMUstateTYPE, "fmi2GetFMUstate");
    BIND(SetFMUstate, fmi2SetFMUstateTYPE, "fmi2SetFMUstate");
    BIND(FreeFMUstate, fmi2FreeFMUstateTYPE, "fmi2FreeFMUstate");
    BIND(SerializedFMUstateSize, fmi2SerializedFMUstateSizeTYPE, "fmi2SerializedFMUstateSize");
    BIND(SerializeFMUstate, fmi2SerializeFMUstateTYPE, "fmi2SerializeFMUstate");
    BIND(DeSerializeFMUstate, fmi2DeSerializeFMUstateTYPE, "fmi2DeSerializeFMUstate");
    BIND(DoStep, fmi2DoStepTYPE, "fmi2DoStep");

    {
        const char *tp = api.GetTypesPlatform();
        const char *ver = api.GetVersion();
        printf("fmi2GetTypesPlatform() = \"%s\", fmi2GetVersion() = \"%s\"\n", tp ? tp : "(null)",
               ver ? ver : "(null)");
        if (!tp || strcmp(tp, fmi2TypesPlatform) != 0) {
            printf("FAIL: types platform is not \"%s\"\n", fmi2TypesPlatform);
            failures++;
        }
        if (!ver || strcmp(ver, fmi2Version) != 0) {
            printf("FAIL: version is not \"%s\"\n", fmi2Version);
            failures++;
        }
    }

    /* 2. instantiate. The callbacks struct lives as long as the instance:
     * FMI 2.0 lets the FMU keep the pointer rather than copy the struct. */
    {
        static int env_token = 42; /* any non-NULL environment pointer */
        static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, &env_token};
        printf("fmi2Instantiate(resourceLocation=\"%s\", guid=\"%s\")\n", uri, argv[2]);
        c = api.Instantiate("hover", fmi2CoSimulation, argv[2], uri, &callbacks, fmi2False,
                            fmi2False);
    }
    if (!c) {
        printf("FAIL: fmi2Instantiate returned NULL\n");
        failures++;
        goto cleanup;
    }
    CHECK_STATUS(api.SetDebugLogging(c, fmi2False, 0, NULL));

    /* 3. initialization */
    /* stop time 11 s: the hover ends at 10 s, the state check below steps
     * another 0.5 s (stepping past a defined stop time is an error) */
    CHECK_STATUS(api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 11.0));
    CHECK_STATUS(api.EnterInitializationMode(c));
    {
        const fmi2Real z0 = -50.0;
        fmi2Integer rotor_model;
        fmi2Boolean six;
        fmi2String loadmap = NULL;
        char loadmap_copy[1024];
        CHECK_STATUS(api.SetReal(c, &vr_z0, 1, &z0));
        CHECK_STATUS(api.GetInteger(c, &vr_rotor_model, 1, &rotor_model));
        CHECK_STATUS(api.SetInteger(c, &vr_rotor_model, 1, &rotor_model));
        CHECK_STATUS(api.GetBoolean(c, &vr_six, 1, &six));
        CHECK_STATUS(api.SetBoolean(c, &vr_six, 1, &six));
        CHECK_STATUS(api.GetString(c, &vr_loadmap, 1, &loadmap));
        if (!loadmap) {
            printf("FAIL: fmi2GetString(loadmap_file) gave NULL\n");
            failures++;
            goto cleanup;
        }
        /* the FMU owns the returned string only until the next call: copy */
        snprintf(loadmap_copy, sizeof loadmap_copy, "%s", loadmap);
        loadmap = loadmap_copy;
        CHECK_STATUS(api.SetString(c, &vr_loadmap, 1, &loadmap));
        printf("rotor_model = %d, six_component_loads = %d, loadmap_file = \"%s\"\n",
               (int)rotor_model, (int)six, loadmap_copy);
    }
    CHECK_STATUS(api.ExitInitializationMode(c));

    /* 4. 10 s of 1 ms steps */
    for (int i = 0; i < n_steps; i++) {
        /* communication point as i*h, not an accumulated sum */
        CHECK_STATUS(api.DoStep(c, i * h, h, fmi2True));
    }
    {
        const fmi2ValueReference vrs[3] = {vr_alt, vr_phi, vr_theta};
        fmi2Real v[3];
        CHECK_STATUS(api.GetReal(c, vrs, 3, v));
        printf("t = %.3f s: altitude = %.9f m, phi = %.3e rad, theta = %.3e rad\n", n_steps * h,
               v[0], v[1], v[2]);
        /* 1 mm: the acceptance bound for an unattended hover over 10 s */
        if (!(fabs(v[0] - 50.0) <= 1e-3)) {
            printf("FAIL: altitude %.9f is not within 1 mm of 50 m\n", v[0]);
            failures++;
        }
        /* symmetric hover has no net moment: what remains is round-off;
         * 1e-9 rad is a million times double-precision noise yet far below
         * any physical effect (the bound of the Python hover tests) */
        if (!(fabs(v[1]) <= 1e-9) || !(fabs(v[2]) <= 1e-9)) {
            printf("FAIL: attitude not level (phi %.3e, theta %.3e)\n", v[1], v[2]);
            failures++;
        }
    }

    /* 5. FMU state functions through the C ABI */
    {
        size_t size = 0;
        fmi2Real alt_before, alt_after;
        CHECK_STATUS(api.GetFMUstate(c, &state));
        CHECK_STATUS(api.SerializedFMUstateSize(c, state, &size));
        if (size == 0) {
            printf("FAIL: serialized FMU state size is 0\n");
            failures++;
            goto cleanup;
        }
        serialized = malloc(size);
        if (!serialized) goto cleanup;
        CHECK_STATUS(api.SerializeFMUstate(c, state, serialized, size));
        CHECK_STATUS(api.GetReal(c, &vr_alt, 1, &alt_before));
        CHECK_STATUS(api.DoStep(c, n_steps * h, 0.5, fmi2False));
        CHECK_STATUS(api.DeSerializeFMUstate(c, serialized, size, &state2));
        CHECK_STATUS(api.SetFMUstate(c, state2));
        CHECK_STATUS(api.GetReal(c, &vr_alt, 1, &alt_after));
        if (memcmp(&alt_before, &alt_after, sizeof alt_before) != 0) {
            printf("FAIL: altitude after restoring the deserialized state %.17g != %.17g\n",
                   alt_after, alt_before);
            failures++;
        }
        printf("FMU state: %zu serialized bytes, restore OK\n", size);
        CHECK_STATUS(api.SetFMUstate(c, state));
        CHECK_STATUS(api.FreeFMUstate(c, &state));
        CHECK_STATUS(api.FreeFMUstate(c, &state2));
        if (state != NULL || state2 != NULL) {
            printf("FAIL: fmi2FreeFMUstate did not set the state pointer to NULL\n");
            failures++;
        }
    }

    CHECK_STATUS(api.Terminate(c));
    CHECK_STATUS(api.Reset(c));

    /* 6. after the reset: initialise again and probe the remaining functions.
     * Their error messages are expected and not counted. */
    {
        int errors_before = n_error_messages;
        failures += probe(c, vr_alt, vr_z0);
        n_error_messages = errors_before;
    }

cleanup:
    if (c) {
        if (state) api.FreeFMUstate(c, &state);
        if (state2) api.FreeFMUstate(c, &state2);
        api.FreeInstance(c);
    }
    free(serialized);
    free(uri);
    if (lib) dlclose(lib);
    if (n_error_messages) {
        printf("FAIL: the FMU logged %d message(s) with status Error or Fatal\n", n_error_messages);
        failures++;
    }
    if (failures) {
        printf("HOVER FAIL (%d failure(s))\n", failures);
        return 1;
    }
    printf("HOVER PASS\n");
    return 0;
}
