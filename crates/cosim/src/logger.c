/*
 * The co-simulation master's fmi2CallbackLogger (src/cosim/library.rs).
 *
 * FMI 2.0 declares the logger C-variadic: `message` is a printf format and
 * the arguments follow it. Stable Rust can call such a function but cannot
 * define one, so this shim does the one thing Rust cannot: it formats the
 * message with the C library's vsnprintf (every printf conversion, exactly as
 * the FMU's own C library would) and hands the finished text to a plain,
 * fixed-arity Rust function whose pointer travels in the component
 * environment.
 *
 * The message is formatted into a stack buffer; when it does not fit, a
 * second pass formats it into a heap buffer of the exact size (va_copy keeps
 * the arguments for that pass). A NULL format is passed on as NULL, an
 * encoding error of vsnprintf as the unformatted format string.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*quadrotor_cosim_sink)(void *context, const char *instance_name, int status,
                                     const char *category, const char *message);

/* What the master passes as fmi2ComponentEnvironment (mirrored by
 * `LogEnvironment` in library.rs, #[repr(C)]). */
typedef struct {
    quadrotor_cosim_sink sink;
    void *context;
} quadrotor_cosim_log_environment;

void quadrotor_cosim_logger(void *environment, const char *instance_name, int status,
                            const char *category, const char *message, ...) {
    const quadrotor_cosim_log_environment *env = environment;
    if (env == NULL || env->sink == NULL) {
        return;
    }
    if (message == NULL) {
        env->sink(env->context, instance_name, status, category, NULL);
        return;
    }
    char small[1024];
    va_list args, again;
    va_start(args, message);
    va_copy(again, args);
    int n = vsnprintf(small, sizeof small, message, args);
    va_end(args);
    if (n < 0) {
        env->sink(env->context, instance_name, status, category, message);
    } else if ((size_t)n < sizeof small) {
        env->sink(env->context, instance_name, status, category, small);
    } else {
        char *big = malloc((size_t)n + 1);
        if (big == NULL) {
            /* out of memory: the truncated text is better than nothing */
            env->sink(env->context, instance_name, status, category, small);
        } else {
            vsnprintf(big, (size_t)n + 1, message, again);
            env->sink(env->context, instance_name, status, category, big);
            free(big);
        }
    }
    va_end(again);
}
