/* The importer's fmi2CallbackLogger: formats the FMU's printf-style message with vsnprintf (any length)
 * and hands the finished text to the Rust sink stored in componentEnvironment. Hidden visibility: this
 * symbol is never exported from any shared library. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*fmi_log_sink)(void *ctx, const char *instance, int status, const char *category,
                             const char *message);

struct fmi_log_env {
    fmi_log_sink sink;
    void *ctx;
};

__attribute__((visibility("hidden"))) void fmi_rs_import_logger(void *env, const char *instance,
                                                                 int status, const char *category,
                                                                 const char *format, ...) {
    struct fmi_log_env *e = (struct fmi_log_env *)env;
    if (e == NULL || e->sink == NULL) return;
    if (format == NULL) format = "";
    char small[1024];
    va_list args, again;
    va_start(args, format);
    va_copy(again, args);
    int n = vsnprintf(small, sizeof small, format, args);
    va_end(args);
    if (n < 0) {
        va_end(again);
        e->sink(e->ctx, instance, status, category, "(the FMU sent an unformattable log message)");
        return;
    }
    if ((size_t)n < sizeof small) {
        va_end(again);
        e->sink(e->ctx, instance, status, category, small);
        return;
    }
    char *big = (char *)malloc((size_t)n + 1);
    if (big == NULL) {
        va_end(again);
        e->sink(e->ctx, instance, status, category, small);
        return;
    }
    vsnprintf(big, (size_t)n + 1, format, again);
    va_end(again);
    e->sink(e->ctx, instance, status, category, big);
    free(big);
}
