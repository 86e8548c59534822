/* The cancel flag of long runs (sj_simulate, sj_optimize): set by a signal
 * handler or another thread, polled by the run. C11 atomic_int (lock-free,
 * so a signal handler may store to it). C++ sources that include the
 * optimiser's headers (the pagmo bridge) cannot name atomic_int: for them
 * SjCancelFlag is opaque, and they read it with sj_cancel_requested(). */
#ifndef SJ_CANCEL_H
#define SJ_CANCEL_H

#ifdef __cplusplus
typedef struct SjCancelFlag SjCancelFlag;
extern "C" {
#else
#include <stdatomic.h>
typedef atomic_int SjCancelFlag;
#endif

/* 1 when the flag is set; 0 when it is not or flag is NULL. */
int sj_cancel_requested(SjCancelFlag *flag);

#ifdef __cplusplus
}
#endif

#endif
