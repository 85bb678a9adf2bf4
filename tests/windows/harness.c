/*
 * A minimal FMI 2.0 co-simulation importer, built from this one file for two platforms:
 *
 *   gcc -std=c11 -O2 -Wall -Wextra harness.c -o harness -ldl                          (Linux)
 *   x86_64-w64-mingw32-gcc -std=c11 -O2 -Wall -Wextra -municode -static -static-libgcc \
 *       harness.c -o harness.exe                                                        (Windows)
 *
 * python-tests/test_windows.py runs the Linux build against binaries/linux64/<id>.so and the
 * Windows build under Wine against binaries/win64/<id>.dll and compares what they write.
 *
 * No FMI header is included: the few types and function pointer types needed are declared
 * below as in the FMI 2.0 standard (fmi2TypesPlatform.h, fmi2FunctionTypes.h, "default" types
 * platform). No XML is parsed either: the test writes a plain-text job file per task.
 *
 * Usage: harness JOB [JOB...]   (the jobs run in order; the exit status is that of the first
 * failing job: 0 success, 1 bad usage or job file, 2 a library or symbol that cannot be
 * loaded, 3 an unexpected fmi2Error/fmi2Fatal (or NULL instance) in run/save/resume, 4 an I/O
 * error on the output files).
 *
 * Job file: one directive per line, `key value`, `#` starts a comment line, blank lines are
 * ignored. Real numbers are given as the 16 hex digits of their IEEE 754 bit pattern
 * (`0x3ff0000000000000` is 1.0) so that no decimal conversion of either C runtime is involved.
 *
 *   mode run|probes|save|resume
 *   library PATH              the .so / .dll (rest of the line, may contain spaces)
 *   guid GUID                 rest of the line
 *   resources URI             fmuResourceLocation, rest of the line
 *   instance NAME             instanceName, rest of the line
 *   start HEX  stop HEX  step HEX   the experiment; t_k = start + k*step
 *   steps N                   number of communication steps (t_N is the stop time)
 *   save_step K               save: steps run before the state is saved;
 *                             resume: the step index at which the state was saved
 *   state_file PATH           save: written; resume: read (raw bytes of fmi2SerializeFMUstate)
 *   values_file PATH          binary output: per recorded row, little-endian doubles
 *                             t_k, then every output in the order of the `output` lines
 *   log_file PATH             text output: calls, statuses and logged messages
 *   input R|I|B VR VALUE      an input / start value set before fmi2EnterInitializationMode
 *                             (R: HEX bits, I: decimal integer, B: 0|1)
 *   output R|I|B VR           an output to record (Integer and Boolean converted to double)
 *   probe_input VR            probes: a Real input to receive NaN (omit if there is none)
 *   probe_param VR            probes: a Real parameter to receive NaN / Inf (omit if none)
 *
 * Rows recorded: run: k = 0 (after fmi2ExitInitializationMode) .. N; save: k = 0 .. K;
 * resume: k = K (right after fmi2SetFMUstate) .. N.
 *
 * Log file lines (messages escaped: backslash as \\, newline as \n, CR as \r):
 *   call NAME -> STATUS        every FMI call the harness makes (status as a number, or
 *                              NULL / instance for fmi2Instantiate)
 *   log STATUS|CATEGORY|MESSAGE   every message passed to the logger callback, formatted with
 *                              vsnprintf (the instance name is written as `instance=NAME`
 *                              on the preceding line only when it differs from the job's)
 *   probe NAME                 start of a probe (probes mode)
 *   note TEXT                  anything else (sizes, counts)
 */

#if defined(_WIN32)
#define __USE_MINGW_ANSI_STDIO 1 /* C99 vsnprintf (returns the needed length) */
#define WIN32_LEAN_AND_MEAN
#include <windows.h>
#else
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#endif

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------------------------------- */
/* FMI 2.0 types (fmi2TypesPlatform.h, fmi2FunctionTypes.h)                                   */

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {
    const fmi2CallbackLogger logger;
    const fmi2CallbackAllocateMemory allocateMemory;
    const fmi2CallbackFreeMemory freeMemory;
    const fmi2StepFinished stepFinished;
    const fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*fmi2InstantiateTYPE)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                             const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef void (*fmi2FreeInstanceTYPE)(fmi2Component);
typedef fmi2Status (*fmi2SetDebugLoggingTYPE)(fmi2Component, fmi2Boolean, size_t, const fmi2String[]);
typedef fmi2Status (*fmi2SetupExperimentTYPE)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                              fmi2Real);
typedef fmi2Status (*fmi2ComponentOnlyTYPE)(fmi2Component); /* enter/exit init, terminate, reset */
typedef fmi2Status (*fmi2GetRealTYPE)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
typedef fmi2Status (*fmi2GetIntegerTYPE)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Integer[]);
typedef fmi2Status (*fmi2GetBooleanTYPE)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Boolean[]);
typedef fmi2Status (*fmi2SetRealTYPE)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]);
typedef fmi2Status (*fmi2SetIntegerTYPE)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[]);
typedef fmi2Status (*fmi2SetBooleanTYPE)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Boolean[]);
typedef fmi2Status (*fmi2GetFMUstateTYPE)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*fmi2SetFMUstateTYPE)(fmi2Component, fmi2FMUstate);
typedef fmi2Status (*fmi2FreeFMUstateTYPE)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*fmi2SerializedFMUstateSizeTYPE)(fmi2Component, fmi2FMUstate, size_t *);
typedef fmi2Status (*fmi2SerializeFMUstateTYPE)(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t);
typedef fmi2Status (*fmi2DeSerializeFMUstateTYPE)(fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate *);
typedef fmi2Status (*fmi2DoStepTYPE)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status (*fmi2GetRealStatusTYPE)(fmi2Component, fmi2StatusKind, fmi2Real *);
typedef const char *(*fmi2GetVersionTYPE)(void);

/* ---------------------------------------------------------------------------------------- */
/* Platform layer: file names are UTF-8 in the job file; Windows opens them as UTF-16.       */

#if defined(_WIN32)
static wchar_t *widen(const char *utf8) {
    int n = MultiByteToWideChar(CP_UTF8, 0, utf8, -1, NULL, 0);
    if (n <= 0) return NULL;
    wchar_t *w = (wchar_t *)malloc((size_t)n * sizeof(wchar_t));
    if (w) MultiByteToWideChar(CP_UTF8, 0, utf8, -1, w, n);
    return w;
}

static FILE *open_file(const char *path, const char *mode) {
    wchar_t *wp = widen(path), *wm = widen(mode);
    FILE *f = (wp && wm) ? _wfopen(wp, wm) : NULL;
    free(wp);
    free(wm);
    return f;
}

typedef HMODULE Library;

static Library load_library(const char *path, char *error, size_t error_size) {
    wchar_t *wp = widen(path);
    Library lib = wp ? LoadLibraryW(wp) : NULL;
    free(wp);
    if (!lib) snprintf(error, error_size, "LoadLibraryW failed (GetLastError %lu)", (unsigned long)GetLastError());
    return lib;
}

static void *symbol(Library lib, const char *name) {
    return (void *)GetProcAddress(lib, name);
}

static void unload_library(Library lib) {
    FreeLibrary(lib);
}
#else
static FILE *open_file(const char *path, const char *mode) {
    return fopen(path, mode);
}

typedef void *Library;

static Library load_library(const char *path, char *error, size_t error_size) {
    Library lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) snprintf(error, error_size, "dlopen failed: %s", dlerror());
    return lib;
}

static void *symbol(Library lib, const char *name) {
    return dlsym(lib, name);
}

static void unload_library(Library lib) {
    dlclose(lib);
}
#endif

/* ---------------------------------------------------------------------------------------- */
/* The job                                                                                   */

enum { MAX_VARS = 4096, LINE = 8192 };

typedef struct {
    char kind; /* 'R', 'I', 'B' */
    fmi2ValueReference vr;
    double real;
    int integer;
} Var;

typedef struct {
    char mode[16];
    char library[LINE], guid[LINE], resources[LINE], instance[LINE];
    char state_file[LINE], values_file[LINE], log_file[LINE];
    double start, stop, step;
    long steps, save_step;
    int has_probe_input, has_probe_param;
    fmi2ValueReference probe_input, probe_param;
    Var inputs[MAX_VARS];
    int n_inputs;
    Var outputs[MAX_VARS];
    int n_outputs;
} Job;

/* The FMI functions of the loaded library. */
static struct {
    fmi2InstantiateTYPE Instantiate;
    fmi2FreeInstanceTYPE FreeInstance;
    fmi2SetDebugLoggingTYPE SetDebugLogging;
    fmi2SetupExperimentTYPE SetupExperiment;
    fmi2ComponentOnlyTYPE EnterInitializationMode, ExitInitializationMode, Terminate, Reset;
    fmi2GetRealTYPE GetReal;
    fmi2GetIntegerTYPE GetInteger;
    fmi2GetBooleanTYPE GetBoolean;
    fmi2SetRealTYPE SetReal;
    fmi2SetIntegerTYPE SetInteger;
    fmi2SetBooleanTYPE SetBoolean;
    fmi2GetFMUstateTYPE GetFMUstate;
    fmi2SetFMUstateTYPE SetFMUstate;
    fmi2FreeFMUstateTYPE FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE DeSerializeFMUstate;
    fmi2DoStepTYPE DoStep;
    fmi2GetRealStatusTYPE GetRealStatus;
    fmi2GetVersionTYPE GetVersion;
} fmi;

static FILE *log_out;          /* the job's log file */
static const char *job_instance; /* the job's instance name */
static int bad_status;         /* an fmi2Error/fmi2Fatal was seen (run/save/resume) */

static void write_escaped(FILE *f, const char *s) {
    for (; *s; s++) {
        if (*s == '\\')
            fputs("\\\\", f);
        else if (*s == '\n')
            fputs("\\n", f);
        else if (*s == '\r')
            fputs("\\r", f);
        else
            fputc(*s, f);
    }
}

/* The logger: formats with vsnprintf and records "status|category|message". */
static void logger(fmi2ComponentEnvironment env, fmi2String instance_name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    char small[1024];
    char *text = small;
    va_list args, copy;
    va_start(args, message);
    va_copy(copy, args);
    int n = message ? vsnprintf(small, sizeof small, message, args) : -1;
    if (n >= (int)sizeof small) {
        text = (char *)malloc((size_t)n + 1);
        if (text) vsnprintf(text, (size_t)n + 1, message, copy);
    }
    va_end(copy);
    va_end(args);
    if (!log_out) return;
    if (instance_name == NULL || job_instance == NULL || strcmp(instance_name, job_instance) != 0) {
        fputs("instance=", log_out);
        write_escaped(log_out, instance_name ? instance_name : "(NULL)");
        fputc('\n', log_out);
    }
    fprintf(log_out, "log %d|", (int)status);
    write_escaped(log_out, category ? category : "(NULL)");
    fputc('|', log_out);
    write_escaped(log_out, n < 0 ? "(NULL or unformattable message)" : (text ? text : "(out of memory)"));
    fputc('\n', log_out);
    if (text != small) free(text);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static void note_call(const char *name, fmi2Status s) {
    fprintf(log_out, "call %s -> %d\n", name, (int)s);
    if (s == fmi2Error || s == fmi2Fatal) bad_status = 1;
}

/* ---------------------------------------------------------------------------------------- */
/* Job file parsing                                                                           */

static unsigned long long bits_of(double x) {
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return (unsigned long long)b;
}

static int parse_bits(const char *s, double *out) {
    char *end;
    unsigned long long bits = strtoull(s, &end, 16);
    if (end == s) return 0;
    uint64_t b = (uint64_t)bits;
    memcpy(out, &b, sizeof *out);
    return 1;
}

static void rest_of_line(char *dst, const char *src) {
    snprintf(dst, LINE, "%s", src);
}

static int parse_var(const char *rest, Var *v, int with_value) {
    char kind;
    unsigned long vr;
    char value[128] = "";
    int n = sscanf(rest, " %c %lu %127s", &kind, &vr, value);
    if (n < 2 || (with_value && n < 3) || (kind != 'R' && kind != 'I' && kind != 'B')) return 0;
    v->kind = kind;
    v->vr = (fmi2ValueReference)vr;
    v->real = 0.0;
    v->integer = 0;
    if (with_value) {
        if (kind == 'R') return parse_bits(value, &v->real);
        v->integer = (int)strtol(value, NULL, 10);
    }
    return 1;
}

static int read_job(const char *path, Job *job) {
    FILE *f = open_file(path, "rb");
    if (!f) {
        fprintf(stderr, "cannot open job file %s\n", path);
        return 0;
    }
    memset(job, 0, sizeof *job);
    static char line[LINE];
    int ok = 1, lineno = 0;
    while (ok && fgets(line, sizeof line, f)) {
        lineno++;
        size_t len = strlen(line);
        while (len && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = 0;
        if (len == 0 || line[0] == '#') continue;
        char *sp = strchr(line, ' ');
        const char *rest = sp ? sp + 1 : "";
        if (sp) *sp = 0;
        const char *key = line;
        if (!strcmp(key, "mode"))
            snprintf(job->mode, sizeof job->mode, "%s", rest);
        else if (!strcmp(key, "library"))
            rest_of_line(job->library, rest);
        else if (!strcmp(key, "guid"))
            rest_of_line(job->guid, rest);
        else if (!strcmp(key, "resources"))
            rest_of_line(job->resources, rest);
        else if (!strcmp(key, "instance"))
            rest_of_line(job->instance, rest);
        else if (!strcmp(key, "state_file"))
            rest_of_line(job->state_file, rest);
        else if (!strcmp(key, "values_file"))
            rest_of_line(job->values_file, rest);
        else if (!strcmp(key, "log_file"))
            rest_of_line(job->log_file, rest);
        else if (!strcmp(key, "start"))
            ok = parse_bits(rest, &job->start);
        else if (!strcmp(key, "stop"))
            ok = parse_bits(rest, &job->stop);
        else if (!strcmp(key, "step"))
            ok = parse_bits(rest, &job->step);
        else if (!strcmp(key, "steps"))
            job->steps = strtol(rest, NULL, 10);
        else if (!strcmp(key, "save_step"))
            job->save_step = strtol(rest, NULL, 10);
        else if (!strcmp(key, "probe_input")) {
            job->has_probe_input = 1;
            job->probe_input = (fmi2ValueReference)strtoul(rest, NULL, 10);
        } else if (!strcmp(key, "probe_param")) {
            job->has_probe_param = 1;
            job->probe_param = (fmi2ValueReference)strtoul(rest, NULL, 10);
        } else if (!strcmp(key, "input"))
            ok = job->n_inputs < MAX_VARS && parse_var(rest, &job->inputs[job->n_inputs++], 1);
        else if (!strcmp(key, "output"))
            ok = job->n_outputs < MAX_VARS && parse_var(rest, &job->outputs[job->n_outputs++], 0);
        else
            ok = 0;
        if (!ok) fprintf(stderr, "%s:%d: bad directive '%s'\n", path, lineno, key);
    }
    fclose(f);
    if (ok && (!job->mode[0] || !job->library[0] || !job->log_file[0])) {
        fprintf(stderr, "%s: mode, library and log_file are required\n", path);
        ok = 0;
    }
    return ok;
}

static int load_symbols(Library lib) {
    struct {
        const char *name;
        void **slot;
    } table[] = {
        {"fmi2Instantiate", (void **)&fmi.Instantiate},
        {"fmi2FreeInstance", (void **)&fmi.FreeInstance},
        {"fmi2SetDebugLogging", (void **)&fmi.SetDebugLogging},
        {"fmi2SetupExperiment", (void **)&fmi.SetupExperiment},
        {"fmi2EnterInitializationMode", (void **)&fmi.EnterInitializationMode},
        {"fmi2ExitInitializationMode", (void **)&fmi.ExitInitializationMode},
        {"fmi2Terminate", (void **)&fmi.Terminate},
        {"fmi2Reset", (void **)&fmi.Reset},
        {"fmi2GetReal", (void **)&fmi.GetReal},
        {"fmi2GetInteger", (void **)&fmi.GetInteger},
        {"fmi2GetBoolean", (void **)&fmi.GetBoolean},
        {"fmi2SetReal", (void **)&fmi.SetReal},
        {"fmi2SetInteger", (void **)&fmi.SetInteger},
        {"fmi2SetBoolean", (void **)&fmi.SetBoolean},
        {"fmi2GetFMUstate", (void **)&fmi.GetFMUstate},
        {"fmi2SetFMUstate", (void **)&fmi.SetFMUstate},
        {"fmi2FreeFMUstate", (void **)&fmi.FreeFMUstate},
        {"fmi2SerializedFMUstateSize", (void **)&fmi.SerializedFMUstateSize},
        {"fmi2SerializeFMUstate", (void **)&fmi.SerializeFMUstate},
        {"fmi2DeSerializeFMUstate", (void **)&fmi.DeSerializeFMUstate},
        {"fmi2DoStep", (void **)&fmi.DoStep},
        {"fmi2GetRealStatus", (void **)&fmi.GetRealStatus},
        {"fmi2GetVersion", (void **)&fmi.GetVersion},
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
        void *p = symbol(lib, table[i].name);
        if (!p) {
            fprintf(stderr, "symbol %s not found\n", table[i].name);
            return 0;
        }
        memcpy(table[i].slot, &p, sizeof p); /* object to function pointer, as POSIX allows */
    }
    return 1;
}

/* ---------------------------------------------------------------------------------------- */
/* Simulation                                                                                 */

static double time_at(const Job *job, long k) {
    return job->start + (double)k * job->step;
}

static fmi2Component instantiate(const Job *job, fmi2Boolean logging_on) {
    fmi2Component c = fmi.Instantiate(job->instance, fmi2CoSimulation, job->guid,
                                      job->resources[0] ? job->resources : NULL, &callbacks, fmi2False, logging_on);
    fprintf(log_out, "call fmi2Instantiate -> %s\n", c ? "instance" : "NULL");
    if (!c) bad_status = 1;
    return c;
}

static int set_inputs(const Job *job, fmi2Component c) {
    for (int i = 0; i < job->n_inputs; i++) {
        const Var *v = &job->inputs[i];
        fmi2Status s;
        if (v->kind == 'R') {
            s = fmi.SetReal(c, &v->vr, 1, &v->real);
            note_call("fmi2SetReal", s);
        } else if (v->kind == 'I') {
            s = fmi.SetInteger(c, &v->vr, 1, &v->integer);
            note_call("fmi2SetInteger", s);
        } else {
            fmi2Boolean b = v->integer ? fmi2True : fmi2False;
            s = fmi.SetBoolean(c, &v->vr, 1, &b);
            note_call("fmi2SetBoolean", s);
        }
        if (s > fmi2Warning) return 0;
    }
    return 1;
}

/* Instantiate, set up the experiment, set the inputs and initialize. */
static fmi2Component start_instance(const Job *job) {
    fmi2Component c = instantiate(job, fmi2False);
    if (!c) return NULL;
    fmi2Status s = fmi.SetupExperiment(c, fmi2False, 0.0, job->start, fmi2True, job->stop);
    note_call("fmi2SetupExperiment", s);
    if (s > fmi2Warning || !set_inputs(job, c)) goto fail;
    s = fmi.EnterInitializationMode(c);
    note_call("fmi2EnterInitializationMode", s);
    if (s > fmi2Warning) goto fail;
    s = fmi.ExitInitializationMode(c);
    note_call("fmi2ExitInitializationMode", s);
    if (s > fmi2Warning) goto fail;
    return c;
fail:
    fmi.FreeInstance(c);
    return NULL;
}

/* Every output of `job`, split by type once. */
typedef struct {
    fmi2ValueReference *vr_r, *vr_i, *vr_b;
    int *pos_r, *pos_i, *pos_b;
    int n_r, n_i, n_b;
    fmi2Real *r;
    fmi2Integer *i;
    fmi2Boolean *b;
    double *row; /* t, then the outputs */
} Recorder;

static int recorder_init(Recorder *rec, const Job *job) {
    int n = job->n_outputs + 1;
    memset(rec, 0, sizeof *rec);
    rec->vr_r = calloc((size_t)n, sizeof *rec->vr_r);
    rec->vr_i = calloc((size_t)n, sizeof *rec->vr_i);
    rec->vr_b = calloc((size_t)n, sizeof *rec->vr_b);
    rec->pos_r = calloc((size_t)n, sizeof(int));
    rec->pos_i = calloc((size_t)n, sizeof(int));
    rec->pos_b = calloc((size_t)n, sizeof(int));
    rec->r = calloc((size_t)n, sizeof *rec->r);
    rec->i = calloc((size_t)n, sizeof *rec->i);
    rec->b = calloc((size_t)n, sizeof *rec->b);
    rec->row = calloc((size_t)n, sizeof *rec->row);
    if (!rec->vr_r || !rec->vr_i || !rec->vr_b || !rec->pos_r || !rec->pos_i || !rec->pos_b || !rec->r || !rec->i ||
        !rec->b || !rec->row)
        return 0;
    for (int k = 0; k < job->n_outputs; k++) {
        const Var *v = &job->outputs[k];
        if (v->kind == 'R') {
            rec->pos_r[rec->n_r] = k + 1;
            rec->vr_r[rec->n_r++] = v->vr;
        } else if (v->kind == 'I') {
            rec->pos_i[rec->n_i] = k + 1;
            rec->vr_i[rec->n_i++] = v->vr;
        } else {
            rec->pos_b[rec->n_b] = k + 1;
            rec->vr_b[rec->n_b++] = v->vr;
        }
    }
    return 1;
}

static void recorder_free(Recorder *rec) {
    free(rec->vr_r);
    free(rec->vr_i);
    free(rec->vr_b);
    free(rec->pos_r);
    free(rec->pos_i);
    free(rec->pos_b);
    free(rec->r);
    free(rec->i);
    free(rec->b);
    free(rec->row);
}

/* Gets every output and appends the row (t, outputs) to `values`. Logs only failing calls. */
static int record(Recorder *rec, const Job *job, fmi2Component c, double t, FILE *values) {
    fmi2Status s;
    rec->row[0] = t;
    if (rec->n_r) {
        s = fmi.GetReal(c, rec->vr_r, (size_t)rec->n_r, rec->r);
        if (s != fmi2OK) note_call("fmi2GetReal", s);
        if (s > fmi2Warning) return 0;
        for (int k = 0; k < rec->n_r; k++) rec->row[rec->pos_r[k]] = rec->r[k];
    }
    if (rec->n_i) {
        s = fmi.GetInteger(c, rec->vr_i, (size_t)rec->n_i, rec->i);
        if (s != fmi2OK) note_call("fmi2GetInteger", s);
        if (s > fmi2Warning) return 0;
        for (int k = 0; k < rec->n_i; k++) rec->row[rec->pos_i[k]] = (double)rec->i[k];
    }
    if (rec->n_b) {
        s = fmi.GetBoolean(c, rec->vr_b, (size_t)rec->n_b, rec->b);
        if (s != fmi2OK) note_call("fmi2GetBoolean", s);
        if (s > fmi2Warning) return 0;
        for (int k = 0; k < rec->n_b; k++) rec->row[rec->pos_b[k]] = rec->b[k] ? 1.0 : 0.0;
    }
    size_t n = (size_t)job->n_outputs + 1;
    return fwrite(rec->row, sizeof(double), n, values) == n;
}

/* Steps from step index `from` to `to`, recording after each step. 0 on failure. */
static int step_range(Recorder *rec, const Job *job, fmi2Component c, long from, long to, FILE *values) {
    int warned = 0;
    for (long k = from; k < to; k++) {
        fmi2Status s = fmi.DoStep(c, time_at(job, k), job->step, fmi2True);
        if (s != fmi2OK) {
            fprintf(log_out, "note step %ld from t_k bits %016llx\n", k, bits_of(time_at(job, k)));
            note_call("fmi2DoStep", s);
        }
        if (s == fmi2Warning) warned++;
        if (s > fmi2Warning) return 0;
        if (!record(rec, job, c, time_at(job, k + 1), values)) return 0;
    }
    fprintf(log_out, "note %ld steps from step %ld, %d with fmi2Warning\n", to - from, from, warned);
    return 1;
}

static int run_simulation(const Job *job) {
    int mode_save = !strcmp(job->mode, "save"), mode_resume = !strcmp(job->mode, "resume");
    FILE *values = open_file(job->values_file, "wb");
    if (!values) {
        fprintf(stderr, "cannot write %s\n", job->values_file);
        return 4;
    }
    Recorder rec;
    int rc = 0;
    fmi2Component c = NULL;
    char *bytes = NULL;
    if (!recorder_init(&rec, job)) {
        rc = 4;
        goto done;
    }
    c = start_instance(job);
    if (!c) {
        rc = 3;
        goto done;
    }
    long first = 0, last = job->steps;
    if (mode_save) last = job->save_step;
    if (mode_resume) {
        first = job->save_step;
        FILE *sf = open_file(job->state_file, "rb");
        if (!sf) {
            fprintf(stderr, "cannot read %s\n", job->state_file);
            rc = 4;
            goto done;
        }
        fseek(sf, 0, SEEK_END);
        long size = ftell(sf);
        fseek(sf, 0, SEEK_SET);
        bytes = (char *)malloc(size > 0 ? (size_t)size : 1);
        size_t got = bytes ? fread(bytes, 1, (size_t)size, sf) : 0;
        fclose(sf);
        if (size <= 0 || got != (size_t)size) {
            rc = 4;
            goto done;
        }
        fprintf(log_out, "note state of %ld bytes read\n", size);
        fmi2FMUstate state = NULL;
        fmi2Status s = fmi.DeSerializeFMUstate(c, bytes, (size_t)size, &state);
        note_call("fmi2DeSerializeFMUstate", s);
        if (s > fmi2Warning) {
            rc = 3;
            goto done;
        }
        s = fmi.SetFMUstate(c, state);
        note_call("fmi2SetFMUstate", s);
        fmi2Status f = fmi.FreeFMUstate(c, &state);
        note_call("fmi2FreeFMUstate", f);
        if (s > fmi2Warning || f > fmi2Warning) {
            rc = 3;
            goto done;
        }
        fmi2Real now = 0.0;
        s = fmi.GetRealStatus(c, fmi2LastSuccessfulTime, &now);
        note_call("fmi2GetRealStatus", s);
        fprintf(log_out, "note time after fmi2SetFMUstate bits %016llx\n", bits_of(now));
    }
    if (!record(&rec, job, c, time_at(job, first), values) || !step_range(&rec, job, c, first, last, values)) {
        rc = 3;
        goto done;
    }
    if (mode_save) {
        fmi2FMUstate state = NULL;
        size_t size = 0;
        fmi2Status s = fmi.GetFMUstate(c, &state);
        note_call("fmi2GetFMUstate", s);
        if (s > fmi2Warning) {
            rc = 3;
            goto done;
        }
        s = fmi.SerializedFMUstateSize(c, state, &size);
        note_call("fmi2SerializedFMUstateSize", s);
        if (s <= fmi2Warning) {
            bytes = (char *)malloc(size ? size : 1);
            s = bytes ? fmi.SerializeFMUstate(c, state, bytes, size) : fmi2Fatal;
            note_call("fmi2SerializeFMUstate", s);
        }
        fmi2Status f = fmi.FreeFMUstate(c, &state);
        note_call("fmi2FreeFMUstate", f);
        if (s > fmi2Warning || f > fmi2Warning) {
            rc = 3;
            goto done;
        }
        fprintf(log_out, "note state of %zu bytes written\n", size);
        FILE *sf = open_file(job->state_file, "wb");
        if (!sf || fwrite(bytes, 1, size, sf) != size) rc = 4;
        if (sf && fclose(sf) != 0) rc = 4;
        if (rc) goto done;
    }
    fmi2Status s = fmi.Terminate(c);
    note_call("fmi2Terminate", s);
    if (s > fmi2Warning) rc = 3;
done:
    if (c) {
        fmi.FreeInstance(c);
        fprintf(log_out, "call fmi2FreeInstance\n");
    }
    free(bytes);
    recorder_free(&rec);
    if (fclose(values) != 0 && !rc) rc = 4;
    if (!rc && bad_status) rc = 3;
    return rc;
}

/* ---------------------------------------------------------------------------------------- */
/* Probes: every bad input the FMU must refuse, with its status and messages.                 */

static void probe(const char *name) {
    fprintf(log_out, "probe %s\n", name);
}

static int run_probes(const Job *job) {
    const char *wrong_guid = "{00000000-0000-0000-0000-000000000000}";
    const fmi2ValueReference unknown_vr = 0x7ffffff0u;
    fmi2ValueReference vr0 = job->n_outputs ? job->outputs[0].vr : 0;
    fmi2Real r = 0.0;
    fmi2Integer i = 0;
    fmi2Boolean b = 0;
    fmi2FMUstate state = NULL;
    fmi2Real nan = NAN, inf = INFINITY;
    fmi2Status s;
    double h = job->step;

    fprintf(log_out, "note fmi2GetVersion %s\n", fmi.GetVersion());

    probe("instantiate with a wrong GUID");
    fmi2Component c = fmi.Instantiate(job->instance, fmi2CoSimulation, wrong_guid,
                                      job->resources[0] ? job->resources : NULL, &callbacks, fmi2False, fmi2True);
    fprintf(log_out, "call fmi2Instantiate -> %s\n", c ? "instance" : "NULL");
    if (c) fmi.FreeInstance(c);

    probe("instantiate as model exchange");
    c = fmi.Instantiate(job->instance, fmi2ModelExchange, job->guid, job->resources[0] ? job->resources : NULL,
                        &callbacks, fmi2False, fmi2True);
    fprintf(log_out, "call fmi2Instantiate -> %s\n", c ? "instance" : "NULL");
    if (c) fmi.FreeInstance(c);

    probe("NULL component");
    note_call("fmi2SetDebugLogging(NULL)", fmi.SetDebugLogging(NULL, fmi2True, 0, NULL));
    note_call("fmi2SetupExperiment(NULL)", fmi.SetupExperiment(NULL, fmi2False, 0.0, job->start, fmi2False, 0.0));
    note_call("fmi2EnterInitializationMode(NULL)", fmi.EnterInitializationMode(NULL));
    note_call("fmi2ExitInitializationMode(NULL)", fmi.ExitInitializationMode(NULL));
    note_call("fmi2DoStep(NULL)", fmi.DoStep(NULL, job->start, h, fmi2True));
    note_call("fmi2GetReal(NULL)", fmi.GetReal(NULL, &vr0, 1, &r));
    note_call("fmi2GetInteger(NULL)", fmi.GetInteger(NULL, &vr0, 1, &i));
    note_call("fmi2GetBoolean(NULL)", fmi.GetBoolean(NULL, &vr0, 1, &b));
    note_call("fmi2SetReal(NULL)", fmi.SetReal(NULL, &vr0, 1, &r));
    note_call("fmi2GetFMUstate(NULL)", fmi.GetFMUstate(NULL, &state));
    note_call("fmi2GetRealStatus(NULL)", fmi.GetRealStatus(NULL, fmi2LastSuccessfulTime, &r));
    note_call("fmi2Terminate(NULL)", fmi.Terminate(NULL));
    note_call("fmi2Reset(NULL)", fmi.Reset(NULL));
    fmi.FreeInstance(NULL);
    fprintf(log_out, "call fmi2FreeInstance(NULL)\n");

    probe("instantiate with logging on");
    c = fmi.Instantiate(job->instance, fmi2CoSimulation, job->guid, job->resources[0] ? job->resources : NULL,
                        &callbacks, fmi2False, fmi2True);
    fprintf(log_out, "call fmi2Instantiate -> %s\n", c ? "instance" : "NULL");
    if (!c) return 3;
    note_call("fmi2SetDebugLogging(on, all)", fmi.SetDebugLogging(c, fmi2True, 0, NULL));
    {
        const fmi2String unknown[] = {"noSuchCategory"};
        note_call("fmi2SetDebugLogging(unknown category)", fmi.SetDebugLogging(c, fmi2True, 1, unknown));
    }

    probe("NaN / Inf to an input and a parameter before initialization");
    if (job->has_probe_input) note_call("fmi2SetReal(input, NaN)", fmi.SetReal(c, &job->probe_input, 1, &nan));
    if (job->has_probe_param) {
        note_call("fmi2SetReal(parameter, NaN)", fmi.SetReal(c, &job->probe_param, 1, &nan));
        note_call("fmi2SetReal(parameter, +Inf)", fmi.SetReal(c, &job->probe_param, 1, &inf));
    }
    note_call("fmi2SetReal(unknown vr)", fmi.SetReal(c, &unknown_vr, 1, &r));
    note_call("fmi2SetReal(NULL array, n=1)", fmi.SetReal(c, NULL, 1, &r));

    probe("a step before initialization");
    note_call("fmi2DoStep(instantiated)", fmi.DoStep(c, job->start, h, fmi2True));

    probe("initialization");
    note_call("fmi2SetupExperiment", fmi.SetupExperiment(c, fmi2False, 0.0, job->start, fmi2True, job->stop));
    if (!set_inputs(job, c)) return 3;
    note_call("fmi2EnterInitializationMode", fmi.EnterInitializationMode(c));
    note_call("fmi2ExitInitializationMode", fmi.ExitInitializationMode(c));

    probe("unknown value reference, NULL output array");
    note_call("fmi2GetReal(unknown vr)", fmi.GetReal(c, &unknown_vr, 1, &r));
    note_call("fmi2GetReal(NULL values, n=1)", fmi.GetReal(c, &vr0, 1, NULL));

    probe("bad steps");
    note_call("fmi2DoStep(negative step)", fmi.DoStep(c, job->start, -h, fmi2True));
    note_call("fmi2DoStep(zero step)", fmi.DoStep(c, job->start, 0.0, fmi2True));
    note_call("fmi2DoStep(NaN step)", fmi.DoStep(c, job->start, nan, fmi2True));
    note_call("fmi2DoStep(NaN time)", fmi.DoStep(c, nan, h, fmi2True));
    note_call("fmi2DoStep(wrong time)", fmi.DoStep(c, job->start + 1.0, h, fmi2True));
    note_call("fmi2DoStep(past the stop time)", fmi.DoStep(c, job->start, (job->stop - job->start) * 2.0, fmi2True));

    probe("a good step, then NaN to the input and Inf to the parameter");
    note_call("fmi2DoStep", fmi.DoStep(c, job->start, h, fmi2True));
    if (job->has_probe_input) note_call("fmi2SetReal(input, NaN)", fmi.SetReal(c, &job->probe_input, 1, &nan));
    if (job->has_probe_param) note_call("fmi2SetReal(parameter, +Inf)", fmi.SetReal(c, &job->probe_param, 1, &inf));
    s = fmi.GetRealStatus(c, fmi2LastSuccessfulTime, &r);
    note_call("fmi2GetRealStatus(fmi2LastSuccessfulTime)", s);
    fprintf(log_out, "note last successful time bits %016llx\n", bits_of(r));

    probe("FMU state: garbage bytes, a NULL state");
    {
        const char garbage[32] = "PTFMUST garbage, not a state";
        fmi2FMUstate got = NULL;
        note_call("fmi2DeSerializeFMUstate(garbage)", fmi.DeSerializeFMUstate(c, garbage, sizeof garbage, &got));
        note_call("fmi2SetFMUstate(NULL)", fmi.SetFMUstate(c, NULL));
        size_t size = 0;
        note_call("fmi2SerializedFMUstateSize(NULL)", fmi.SerializedFMUstateSize(c, NULL, &size));
    }

    probe("terminate, then a step");
    note_call("fmi2Terminate", fmi.Terminate(c));
    note_call("fmi2DoStep(terminated)", fmi.DoStep(c, job->start + h, h, fmi2True));
    fmi.FreeInstance(c);
    fprintf(log_out, "call fmi2FreeInstance\n");
    return 0; /* the statuses are what the probes are about: bad ones are expected */
}

/* ---------------------------------------------------------------------------------------- */

static int run_job(const char *path) {
    static Job job;
    if (!read_job(path, &job)) return 1;
    log_out = open_file(job.log_file, "wb"); /* binary: the same "\n" on both platforms */
    if (!log_out) {
        fprintf(stderr, "cannot write %s\n", job.log_file);
        return 4;
    }
    job_instance = job.instance;
    bad_status = 0;
    char error[1024] = "";
    Library lib = load_library(job.library, error, sizeof error);
    int rc;
    if (!lib) {
        fprintf(stderr, "%s: %s\n", job.library, error);
        fprintf(log_out, "note cannot load the library: %s\n", error);
        rc = 2;
    } else if (!load_symbols(lib)) {
        rc = 2;
    } else if (!strcmp(job.mode, "probes")) {
        rc = run_probes(&job);
    } else if (!strcmp(job.mode, "run") || !strcmp(job.mode, "save") || !strcmp(job.mode, "resume")) {
        rc = run_simulation(&job);
    } else {
        fprintf(stderr, "%s: unknown mode '%s'\n", path, job.mode);
        rc = 1;
    }
    fprintf(log_out, "note exit %d\n", rc);
    if (fclose(log_out) != 0 && !rc) rc = 4;
    log_out = NULL;
    if (lib) unload_library(lib);
    if (rc) fprintf(stderr, "job %s failed with status %d (see %s)\n", path, rc, job.log_file);
    return rc;
}

static int harness_main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: %s JOB [JOB...]\n", argv[0]);
        return 1;
    }
    int rc = 0;
    for (int k = 1; k < argc; k++) {
        int r = run_job(argv[k]);
        if (r && !rc) rc = r;
    }
    return rc;
}

#if defined(_WIN32)
/* Arguments arrive as UTF-16; the rest of the harness works in UTF-8. */
int wmain(int argc, wchar_t **wargv) {
    char **argv = (char **)calloc((size_t)argc + 1, sizeof(char *));
    for (int k = 0; argv && k < argc; k++) {
        int n = WideCharToMultiByte(CP_UTF8, 0, wargv[k], -1, NULL, 0, NULL, NULL);
        argv[k] = (char *)malloc(n > 0 ? (size_t)n : 1);
        if (argv[k]) WideCharToMultiByte(CP_UTF8, 0, wargv[k], -1, argv[k], n, NULL, NULL);
    }
    return argv ? harness_main(argc, argv) : 1;
}
#else
int main(int argc, char **argv) {
    return harness_main(argc, argv);
}
#endif
