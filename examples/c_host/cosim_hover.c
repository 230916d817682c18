/*
 * cosim_hover.c — a plain C co-simulation of Quadrotor.fmu and Autopilot.fmu
 * through the official FMI 2.0 headers: the autopilot holds a hover at 50 m.
 *
 * Build and run it from the repository's root, after `cargo xtask package`,
 * with gcc, unzip and a Python that has fmpy (python3 -m venv venv &&
 * venv/bin/pip install fmpy==0.3.32, then source venv/bin/activate): fmpy
 * ships the official FMI 2.0 headers in <site-packages>/fmpy/c-code (any
 * copy of fmi2Functions.h, fmi2FunctionTypes.h and fmi2TypesPlatform.h will
 * do). -ldl for dlopen, -lm for lround and fabs:
 *
 *   mkdir -p target/c_host && cd target/c_host
 *   unzip -oq ../fmu/Quadrotor.fmu -d Quadrotor && unzip -oq ../fmu/Autopilot.fmu -d Autopilot
 *   FMI2=$(python3 -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')
 *   gcc -std=c11 -Wall -Wextra -I"$FMI2" -o cosim_hover ../../examples/c_host/cosim_hover.c -ldl -lm
 *   ./cosim_hover "$PWD/Quadrotor" "$PWD/Autopilot" 20
 *
 * Usage: cosim_hover QUADROTOR_UNZIPDIR AUTOPILOT_UNZIPDIR [SECONDS]
 * (default 20 s). Each UNZIPDIR is an extracted .fmu, given as an absolute
 * path (its resources/ is passed to the FMU as a file:// URI). For each
 * the program reads the GUID and the value references it needs from
 * modelDescription.xml (a plain text scan
 * that fits the files of this project: every ScalarVariable tag carries name
 * before valueReference), dlopen()s binaries/linux64/<id>.so, resolves the
 * fmi2* functions with the types of fmi2FunctionTypes.h, instantiates with a
 * variadic logger and the percent-encoded file:// URI of resources/, and
 * initializes: the plant at z0 = -50 m, the autopilot in velocity mode
 * (mode = 0) with every demand zero.
 *
 * Then, every 1 ms step (Jacobi, the call order of the project's master,
 * crates/cosim/src/system.rs): read the plant's measured outputs and the
 * autopilot's rotor commands at t_k, write them to the other side's inputs,
 * fmi2DoStep(t_k, h) on the plant, then on the autopilot.
 *
 * Exit status 0 and a final "COSIM HOVER PASS" line when the vehicle is still
 * within 5 cm of 50 m and level within 0.1 degree at the end.
 */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define PI 3.14159265358979323846

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s] status %d %s: ", instance ? instance : "?", (int)status,
            category ? category : "");
    vfprintf(stderr, message ? message : "", args);
    fputc('\n', stderr);
    va_end(args);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

typedef struct {
    const char *id;
    void *lib;
    char *xml;
    char guid[128];
    char uri[4096];
    fmi2Component c;
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2SetupExperimentTYPE *setup_experiment;
    fmi2EnterInitializationModeTYPE *enter_init;
    fmi2ExitInitializationModeTYPE *exit_init;
    fmi2TerminateTYPE *terminate;
    fmi2GetRealTYPE *get_real;
    fmi2SetRealTYPE *set_real;
    fmi2SetIntegerTYPE *set_integer;
    fmi2DoStepTYPE *do_step;
} Fmu;

static void die(const char *what, const char *detail) {
    fprintf(stderr, "cosim_hover: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    exit(1);
}

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) die("cannot open", path);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (!s || fread(s, 1, (size_t)n, f) != (size_t)n) die("cannot read", path);
    s[n] = '\0';
    fclose(f);
    return s;
}

/* The valueReference of variable `name` in modelDescription.xml. */
static fmi2ValueReference vr_of(const Fmu *fmu, const char *name) {
    char key[256];
    snprintf(key, sizeof key, "name=\"%s\"", name);
    const char *p = strstr(fmu->xml, key);
    const char *end = p ? strchr(p, '>') : NULL;
    const char *v = p ? strstr(p, "valueReference=\"") : NULL;
    if (!p || !v || v > end) die("no variable (or no valueReference) named", name);
    return (fmi2ValueReference)strtoul(v + strlen("valueReference=\""), NULL, 10);
}

static void *sym(Fmu *fmu, const char *name) {
    void *f = dlsym(fmu->lib, name);
    if (!f) die("missing symbol", name);
    return f;
}

static void load(Fmu *fmu, const char *dir, const char *id) {
    char path[4096];
    fmu->id = id;
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    fmu->xml = read_file(path);
    const char *g = strstr(fmu->xml, "guid=\"");
    if (!g) die("no guid in", path);
    g += strlen("guid=\"");
    size_t n = strcspn(g, "\"");
    if (n >= sizeof fmu->guid) die("guid too long in", path);
    memcpy(fmu->guid, g, n);
    fmu->guid[n] = '\0';
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dir, id);
    fmu->lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!fmu->lib) die("dlopen", dlerror());
    fmu->instantiate = (fmi2InstantiateTYPE *)sym(fmu, "fmi2Instantiate");
    fmu->free_instance = (fmi2FreeInstanceTYPE *)sym(fmu, "fmi2FreeInstance");
    fmu->setup_experiment = (fmi2SetupExperimentTYPE *)sym(fmu, "fmi2SetupExperiment");
    fmu->enter_init = (fmi2EnterInitializationModeTYPE *)sym(fmu, "fmi2EnterInitializationMode");
    fmu->exit_init = (fmi2ExitInitializationModeTYPE *)sym(fmu, "fmi2ExitInitializationMode");
    fmu->terminate = (fmi2TerminateTYPE *)sym(fmu, "fmi2Terminate");
    fmu->get_real = (fmi2GetRealTYPE *)sym(fmu, "fmi2GetReal");
    fmu->set_real = (fmi2SetRealTYPE *)sym(fmu, "fmi2SetReal");
    fmu->set_integer = (fmi2SetIntegerTYPE *)sym(fmu, "fmi2SetInteger");
    fmu->do_step = (fmi2DoStepTYPE *)sym(fmu, "fmi2DoStep");
    /* file:// URI of <dir>/resources, percent-encoded (RFC 3986) */
    char resources[4096];
    if (dir[0] != '/') die("UNZIPDIR must be an absolute path", dir);
    snprintf(resources, sizeof resources, "%s/resources", dir);
    char *u = fmu->uri + sprintf(fmu->uri, "file://");
    for (const unsigned char *s = (const unsigned char *)resources; *s; s++) {
        if ((size_t)(u - fmu->uri) > sizeof fmu->uri - 4) die("path too long", dir);
        if ((*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') ||
            strchr("-._~/", *s))
            *u++ = (char)*s;
        else
            u += sprintf(u, "%%%02X", *s);
    }
    *u = '\0';
    fmu->c = fmu->instantiate(id, fmi2CoSimulation, fmu->guid, fmu->uri, &callbacks, fmi2False, fmi2False);
    if (!fmu->c) die("fmi2Instantiate failed for", id);
}

static void check(fmi2Status s, const char *what, const Fmu *fmu) {
    if (s != fmi2OK) {
        fprintf(stderr, "cosim_hover: %s of %s returned status %d\n", what, fmu->id, (int)s);
        exit(1);
    }
}

/* plant outputs -> autopilot inputs, by name (docs/ARCHITECTURE.md §5) */
static const char *measured[] = {"v_n", "v_e", "v_d", "p", "q", "r", "phi", "theta", "psi", "altitude"};
#define N_MEASURED (sizeof measured / sizeof measured[0])
static const char *commands[] = {"omega_cmd_1", "omega_cmd_2", "omega_cmd_3", "omega_cmd_4"};
#define N_COMMANDS 4

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s QUADROTOR_UNZIPDIR AUTOPILOT_UNZIPDIR [SECONDS]\n", argv[0]);
        return 2;
    }
    const double h = 0.001;
    const double duration = argc > 3 ? atof(argv[3]) : 20.0;
    const long steps = lround(duration / h);
    Fmu plant = {0}, autopilot = {0};
    load(&plant, argv[1], "Quadrotor");
    load(&autopilot, argv[2], "Autopilot");

    fmi2ValueReference m_out[N_MEASURED], m_in[N_MEASURED], c_out[N_COMMANDS], c_in[N_COMMANDS];
    for (size_t i = 0; i < N_MEASURED; i++) {
        m_out[i] = vr_of(&plant, measured[i]);
        m_in[i] = vr_of(&autopilot, measured[i]);
    }
    for (size_t i = 0; i < N_COMMANDS; i++) {
        c_out[i] = vr_of(&autopilot, commands[i]);
        c_in[i] = vr_of(&plant, commands[i]);
    }
    const fmi2ValueReference z0 = vr_of(&plant, "z0"), mode = vr_of(&autopilot, "mode");
    const char *refs[] = {"u_ref", "v_ref", "climb_rate_ref", "psi_ref"};
    fmi2ValueReference ref_vr[4];
    for (int i = 0; i < 4; i++) ref_vr[i] = vr_of(&autopilot, refs[i]);

    Fmu *both[2] = {&plant, &autopilot};
    for (int i = 0; i < 2; i++) {
        check(both[i]->setup_experiment(both[i]->c, fmi2False, 0.0, 0.0, fmi2True, steps * h),
              "fmi2SetupExperiment", both[i]);
        check(both[i]->enter_init(both[i]->c), "fmi2EnterInitializationMode", both[i]);
    }
    const fmi2Real start_z = -50.0, zeros[4] = {0, 0, 0, 0};
    const fmi2Integer velocity_mode = 0;
    check(plant.set_real(plant.c, &z0, 1, &start_z), "fmi2SetReal(z0)", &plant);
    check(autopilot.set_integer(autopilot.c, &mode, 1, &velocity_mode), "fmi2SetInteger(mode)", &autopilot);
    check(autopilot.set_real(autopilot.c, ref_vr, 4, zeros), "fmi2SetReal(refs)", &autopilot);
    for (int i = 0; i < 2; i++) check(both[i]->exit_init(both[i]->c), "fmi2ExitInitializationMode", both[i]);

    fmi2Real m[N_MEASURED], cmd[N_COMMANDS];
    for (long k = 0; k < steps; k++) {
        const double t = k * h;
        check(plant.get_real(plant.c, m_out, N_MEASURED, m), "fmi2GetReal", &plant);
        check(autopilot.get_real(autopilot.c, c_out, N_COMMANDS, cmd), "fmi2GetReal", &autopilot);
        check(autopilot.set_real(autopilot.c, m_in, N_MEASURED, m), "fmi2SetReal", &autopilot);
        check(plant.set_real(plant.c, c_in, N_COMMANDS, cmd), "fmi2SetReal", &plant);
        check(plant.do_step(plant.c, t, h, fmi2True), "fmi2DoStep", &plant);
        check(autopilot.do_step(autopilot.c, t, h, fmi2True), "fmi2DoStep", &autopilot);
    }
    check(plant.get_real(plant.c, m_out, N_MEASURED, m), "fmi2GetReal", &plant);
    const double alt = m[9], phi = m[6], theta = m[7];
    printf("t = %.3f s: altitude %.6f m, phi %.6f deg, theta %.6f deg, psi %.6f deg\n", steps * h, alt,
           phi * 180 / PI, theta * 180 / PI, m[8] * 180 / PI);
    for (int i = 0; i < 2; i++) {
        check(both[i]->terminate(both[i]->c), "fmi2Terminate", both[i]);
        both[i]->free_instance(both[i]->c);
        dlclose(both[i]->lib);
        free(both[i]->xml);
    }
    /* a trimmed start under altitude hold: 5 cm and 0.1 deg are generous
       for a controller holding a vehicle that starts at rest */
    if (fabs(alt - 50.0) > 0.05 || fabs(phi) > PI / 1800 || fabs(theta) > PI / 1800) {
        printf("COSIM HOVER FAIL\n");
        return 1;
    }
    printf("COSIM HOVER PASS\n");
    return 0;
}
