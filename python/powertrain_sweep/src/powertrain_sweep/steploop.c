/* The stepping loop of a run (python/powertrain_sweep, worker.py), native.
 *
 * Built by native.py with the system C compiler into a plain shared library (no Python
 * headers: `cc -O2 -shared -fPIC`) and called through cffi in ABI mode, with the FMU's own
 * fmi2DoStep / fmi2GetReal / fmi2GetInteger (or fmi2GetBoolean: fmi2Boolean is an int) as
 * function pointers. It does what the Python loop of worker.py does, in the same order, so that
 * both give the same bits: for each step j in [k0, k1): fmi2DoStep(c, times[j], h, fmi2True),
 * stop at the first status above fmi2Warning, then every reader whose `every` divides j + 1
 * reads its outputs into row (j + 1) / every of its buffer. No floating-point arithmetic is
 * done here (the communication points come in `times`).
 */
#include <stddef.h>

typedef int (*sweep_do_step)(void *c, double t, double h, int no_set_prior);
typedef int (*sweep_get_real)(void *c, const unsigned int *vr, size_t n, double *value);
typedef int (*sweep_get_int)(void *c, const unsigned int *vr, size_t n, int *value);

struct sweep_reader {
    int kind;               /* 0: fmi2GetReal into doubles, 1: fmi2GetInteger/Boolean into ints */
    sweep_get_real get_real;
    sweep_get_int get_int;
    const unsigned int *vr;
    size_t n;               /* outputs per row */
    void *base;             /* row 0 of a C-contiguous (rows, n) array */
    long every;             /* read after steps j with (j + 1) % every == 0, into row (j + 1) / every */
};

/* Runs steps k0 .. k1 - 1. Returns k1 if all went through, else the index of the step (or of
 * the read after it) that returned a status above fmi2Warning, with the status in *status and
 * *what set to 0 for fmi2DoStep, 1 + r for reader r. */
long sweep_steps(sweep_do_step do_step, void *c, const double *times, double h, long k0, long k1,
                 const struct sweep_reader *readers, int n_readers, int *status, int *what)
{
    long next[16]; /* per reader: the next j + 1 it reads after */
    int r;
    long j;
    if (n_readers > 16) {
        *status = 3;
        *what = -1;
        return k0;
    }
    for (r = 0; r < n_readers; r++) {
        long e = readers[r].every;
        next[r] = (k0 / e + 1) * e; /* the first multiple of e above k0 */
    }
    for (j = k0; j < k1; j++) {
        int st = do_step(c, times[j], h, 1);
        if (st > 1) {
            *status = st;
            *what = 0;
            return j;
        }
        for (r = 0; r < n_readers; r++) {
            const struct sweep_reader *rd = &readers[r];
            if (j + 1 == next[r]) {
                size_t row = (size_t)(next[r] / rd->every);
                int s;
                if (rd->kind == 0)
                    s = rd->get_real(c, rd->vr, rd->n, (double *)rd->base + row * rd->n);
                else
                    s = rd->get_int(c, rd->vr, rd->n, (int *)rd->base + row * rd->n);
                if (s > 1) {
                    *status = s;
                    *what = 1 + r;
                    return j;
                }
                next[r] += rd->every;
            }
        }
    }
    *status = 0;
    *what = 0;
    return k1;
}

/* The benchmark's reference: the same steps, nothing else. */
long sweep_bare_steps(sweep_do_step do_step, void *c, const double *times, double h, long k0, long k1,
                      int *status)
{
    long j;
    for (j = k0; j < k1; j++) {
        int st = do_step(c, times[j], h, 1);
        if (st > 1) {
            *status = st;
            return j;
        }
    }
    *status = 0;
    return k1;
}
