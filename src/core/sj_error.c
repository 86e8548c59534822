#include "sj_error.h"

#include <stdarg.h>
#include <stdio.h>

int sj_err(SjErr *e, int code, const char *fmt, ...)
{
    if (e) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(e->msg, sizeof e->msg, fmt, ap);
        va_end(ap);
        e->code = code;
    }
    return code;
}

const char *sj_strerror(int code)
{
    switch (code) {
    case SJ_OK: return "success";
    case SJ_EINVAL: return "invalid parameter";
    case SJ_ENOMEM: return "out of memory";
    case SJ_ENONFINITE: return "non-finite value during the run";
    case SJ_EMAXSTEPS: return "step budget exhausted";
    case SJ_EUSER: return "user callback failed";
    case SJ_EINTR: return "interrupted";
    case SJ_EIO: return "input/output error";
    case SJ_ENOTFOUND: return "not found";
    case SJ_ESTEP: return "step size too small";
    default: return "unknown error";
    }
}
