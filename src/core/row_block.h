/* The memory a trajectory's columns live in: one block for all of them
 * (trajectory.c). Fresh memory costs a page fault per 4 kB page on first
 * touch, which dominated making many rows (43 000 rows of 16 columns:
 * 5.5 MB, 1 400 faults); so the last block given back is kept for the
 * next trajectory that needs one (one spare block in the process, at most
 * SJ_BLOCK_SPARE_MAX bytes), and a large new block asks the kernel for
 * huge pages. Thread-safe. */
#ifndef SJ_ROW_BLOCK_H
#define SJ_ROW_BLOCK_H

#include <stddef.h>

#define SJ_BLOCK_SPARE_MAX ((size_t)256 << 20)

/* A block of at least bytes (its size in *got); NULL when out of memory. */
void *sj_block_get(size_t bytes, size_t *got);

/* Gives the block p of size bytes (from sj_block_get) back. */
void sj_block_put(void *p, size_t bytes);

#endif
