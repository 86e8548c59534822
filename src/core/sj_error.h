/* Status codes and the error record shared by every module of skipjet.
 * The core never prints: a failing call returns a negative SJ_E* code and,
 * when given an SjErr, fills it with a one-line message that names the
 * parameter and its value. */
#ifndef SJ_ERROR_H
#define SJ_ERROR_H

enum {
    SJ_OK = 0,
    SJ_EINVAL = -1,     /* bad parameter (the message names it) */
    SJ_ENOMEM = -2,     /* allocation failed */
    SJ_ENONFINITE = -3, /* a non-finite value appeared during a run */
    SJ_EMAXSTEPS = -4,  /* step budget exhausted */
    SJ_EUSER = -5,      /* a user callback failed */
    SJ_EINTR = -6,      /* interrupted (SIGINT, cancel flag) */
    SJ_EIO = -7,        /* file or pipe error */
    SJ_ENOTFOUND = -8,  /* a named thing does not exist */
    SJ_ESTEP = -9       /* step size underflow in the adaptive method */
};

#define SJ_ERRMSG_MAX 256

typedef struct SjErr {
    int code;
    char msg[SJ_ERRMSG_MAX];
} SjErr;

/* Sets e (if not NULL) and returns code, so callers can write
 * `return sj_err(e, SJ_EINVAL, "vehicle.mass: must be > 0 (got %g)", m);` */
int sj_err(SjErr *e, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

const char *sj_strerror(int code);

/* v for a message: a NaN of either sign prints as "nan" (printf shows a
 * negative NaN, 0/0 on x86, as "-nan"). */
static inline double sj_printable(double v)
{
    return v != v ? __builtin_nan("") : v;
}

#endif
