#define _GNU_SOURCE
#include "row_block.h"

#include <stdatomic.h>
#include <stdlib.h>
#include <sys/mman.h>

/* Blocks from 2 MB on are 2 MB aligned, whole huge pages. */
#define HUGE ((size_t)2 << 20)

/* the spare block and its size */
typedef struct Spare {
    void *p;
    size_t bytes;
} Spare;

static _Atomic(Spare *) spare;

void *sj_block_get(size_t bytes, size_t *got)
{
    Spare *s = atomic_exchange(&spare, NULL);
    if (s) {
        /* the spare fits when it is large enough and not far larger */
        if (s->bytes >= bytes && s->bytes / 4 <= bytes) {
            void *p = s->p;
            *got = s->bytes;
            free(s);
            return p;
        }
        free(s->p);
        free(s);
    }
    if (bytes < HUGE) {
        *got = bytes;
        return malloc(bytes);
    }
    size_t n = (bytes + HUGE - 1) / HUGE * HUGE;
    void *p = aligned_alloc(HUGE, n);
#ifdef MADV_HUGEPAGE
    if (p) madvise(p, n, MADV_HUGEPAGE); /* a hint: fewer faults where the kernel has huge pages */
#endif
    *got = n;
    return p;
}

void sj_block_put(void *p, size_t bytes)
{
    if (!p) return;
    Spare *s = bytes <= SJ_BLOCK_SPARE_MAX ? malloc(sizeof *s) : NULL;
    if (!s) {
        free(p);
        return;
    }
    s->p = p, s->bytes = bytes;
    Spare *old = atomic_exchange(&spare, s);
    if (old) {
        free(old->p);
        free(old);
    }
}
