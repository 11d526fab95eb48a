/* A tiny FMI 2.0 Co-Simulation FMU written independently of kingpin: a first-order lag
 * dx/dt = (u - x)/T, integrated exactly over each step (x += (u - x)(1 - exp(-h/T))).
 * Value references: 0 time, 1 u (input), 2 T (parameter), 3 x (output). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef void *C;
typedef unsigned int VR;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *alloc, *free_, *step;
    void *env;
} Callbacks;
typedef struct { double r[4]; Callbacks cb; } Lag;

#define EXPORT __attribute__((visibility("default")))
EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }
EXPORT int fmi2SetDebugLogging(C c, int on, size_t n, const char *const *cats) { return 0; }
EXPORT C fmi2Instantiate(const char *name, int type, const char *guid, const char *res, const Callbacks *cb, int vis, int log) {
    if (strcmp(guid, "{lag-0001}") != 0) {
        if (cb && cb->logger) cb->logger(cb->env, name, 3, "logStatusError", "wrong guid %s (expected %s)", guid, "{lag-0001}");
        return NULL;
    }
    Lag *l = calloc(1, sizeof *l);
    l->r[2] = 0.5;
    l->cb = *cb;
    l->cb.logger(l->cb.env, name, 0, "logEvents", "lag instantiated with T = %g s", l->r[2]);
    return l;
}
EXPORT void fmi2FreeInstance(C c) { free(c); }
EXPORT int fmi2SetupExperiment(C c, int a, double b, double t0, int d, double e) { ((Lag *)c)->r[0] = t0; return 0; }
EXPORT int fmi2EnterInitializationMode(C c) { return 0; }
EXPORT int fmi2ExitInitializationMode(C c) { return 0; }
EXPORT int fmi2Terminate(C c) { return 0; }
EXPORT int fmi2Reset(C c) { Lag *l = c; l->r[0] = l->r[1] = l->r[3] = 0; l->r[2] = 0.5; return 0; }
EXPORT int fmi2GetReal(C c, const VR *vr, size_t n, double *v) { for (size_t i = 0; i < n; i++) { if (vr[i] > 3) return 3; v[i] = ((Lag *)c)->r[vr[i]]; } return 0; }
EXPORT int fmi2SetReal(C c, const VR *vr, size_t n, const double *v) { for (size_t i = 0; i < n; i++) { if (vr[i] != 1 && vr[i] != 2) return 3; ((Lag *)c)->r[vr[i]] = v[i]; } return 0; }
EXPORT int fmi2GetInteger(C c, const VR *vr, size_t n, int *v) { return n ? 3 : 0; }
EXPORT int fmi2GetBoolean(C c, const VR *vr, size_t n, int *v) { return n ? 3 : 0; }
EXPORT int fmi2GetString(C c, const VR *vr, size_t n, const char **v) { return n ? 3 : 0; }
EXPORT int fmi2SetInteger(C c, const VR *vr, size_t n, const int *v) { return n ? 3 : 0; }
EXPORT int fmi2SetBoolean(C c, const VR *vr, size_t n, const int *v) { return n ? 3 : 0; }
EXPORT int fmi2SetString(C c, const VR *vr, size_t n, const char *const *v) { return n ? 3 : 0; }
EXPORT int fmi2GetFMUstate(C c, void **s) { return 3; }
EXPORT int fmi2SetFMUstate(C c, void *s) { return 3; }
EXPORT int fmi2FreeFMUstate(C c, void **s) { return 3; }
EXPORT int fmi2SerializedFMUstateSize(C c, void *s, size_t *n) { return 3; }
EXPORT int fmi2SerializeFMUstate(C c, void *s, char *b, size_t n) { return 3; }
EXPORT int fmi2DeSerializeFMUstate(C c, const char *b, size_t n, void **s) { return 3; }
EXPORT int fmi2GetDirectionalDerivative(C c, const VR *a, size_t na, const VR *b, size_t nb, const double *x, double *y) { return 3; }
EXPORT int fmi2SetRealInputDerivatives(C c, const VR *vr, size_t n, const int *o, const double *v) { return 3; }
EXPORT int fmi2GetRealOutputDerivatives(C c, const VR *vr, size_t n, const int *o, double *v) { return 3; }
EXPORT int fmi2DoStep(C c, double t, double h, int np) {
    Lag *l = c;
    l->r[3] += (l->r[1] - l->r[3]) * (1.0 - exp(-h / l->r[2]));
    l->r[0] = t + h;
    return 0;
}
EXPORT int fmi2CancelStep(C c) { return 3; }
EXPORT int fmi2GetStatus(C c, int s, int *v) { return 3; }
EXPORT int fmi2GetRealStatus(C c, int s, double *v) { return 3; }
EXPORT int fmi2GetIntegerStatus(C c, int s, int *v) { return 3; }
EXPORT int fmi2GetBooleanStatus(C c, int s, int *v) { return 3; }
EXPORT int fmi2GetStringStatus(C c, int s, const char **v) { return 3; }
