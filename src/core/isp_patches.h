/* The bicubic patches of an Isp table (SjIspModel.patch): built once per
 * table, not once per model. A flight's set-up prepares its model afresh,
 * and building the patches was most of that (16 000 instructions for
 * Table 1's, a tenth of the cost of a whole 85 s burn's right-hand sides);
 * the patches of Table 1 are built once per process and those of the last
 * few other tables are kept, so a scenario's own table is built once
 * however many flights (and threads) fly it. */
#ifndef SJ_ISP_PATCHES_H
#define SJ_ISP_PATCHES_H

#include "isp.h"

/* Fills m->patch for m->tab: copied from the patches built before for a
 * table equal to it (same sizes, axes and values), else built and kept.
 * Thread-safe. */
void sj_isp_patches(SjIspModel *m);

/* Builds them afresh, as sj_isp_patches did before it kept any: for the
 * tests, which check that a kept copy is the same. */
void sj_isp_patches_build(SjIspModel *m);

#endif
