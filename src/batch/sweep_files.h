/* The files of a sweep's output folder:
 *   points.csv  the header, then one row per point in index order;
 *               appended a chunk at a time with one write per chunk;
 *   manifest    key=value lines: the plan's hash, skipjet's version, the
 *               seed and counts, the shard and its index range, and a
 *               checkpoint of points.csv (next index, its byte size),
 *               rewritten whole (temporary file and rename) at most once a
 *               second and at the end. A resume keeps every whole row
 *               past the checkpoint (each row is a pure function of its
 *               index, so any complete one is as good as a new one: rows
 *               end in '\n' and are written in order, one write per chunk)
 *               and cuts the file after the last one, so a killed run loses
 *               only the rows it had not written whole;
 *   stats.csv   one row per output (SJ_STATS_CSV_HEADER), and
 *   events.csv  one row per event, both written at the end from
 *               points.csv itself, so a resumed or merged run writes the
 *               same bytes as one run without a break. */
#ifndef SJ_SWEEP_FILES_H
#define SJ_SWEEP_FILES_H

#include <stdint.h>

#include "plan.h"
#include "plan_stats.h"

typedef struct SjManifest {
    char version[32];
    char hash[20];
    char plan[512];
    long points;          /* of the whole plan */
    unsigned long long seed;
    int shard_k, shard_n;
    long first, end;      /* this folder's index range */
    long next;            /* points.csv holds first .. next-1 */
    long long bytes;      /* points.csv's size up to next */
    long failed;          /* at completion */
    int complete;
    int merged_from;      /* shard folders merged into this one (0: a run) */
    int ninput, noutput, nevent;
    char input[SJ_PLAN_MAX_INPUTS][48];
    char output[SJ_PLAN_MAX_OUTPUTS][32];
    char event[SJ_PLAN_MAX_EVENTS][64];
} SjManifest;

/* The manifest's skeleton for plan p (hash, counts, names). */
void sj_manifest_from_plan(SjManifest *m, const SjPlan *p, const char *hash, const char *plan_path);

/* sync 0: no fsync (a killed process loses nothing; the per-chunk
 * updates take this path), 1: fsync before the rename. */
int sj_manifest_write(const char *dir, const SjManifest *m, int sync, SjErr *err);
/* SJ_ENOTFOUND when dir has no manifest. */
int sj_manifest_read(const char *dir, SjManifest *m, SjErr *err);

/* A plan with the manifest's inputs, outputs and events, enough to read
 * points.csv and write the statistics (skipjet merge has no plan file). */
int sj_manifest_shape(const SjManifest *m, SjPlan *p, SjErr *err);

/* Writes data to path whole or not at all (temporary file, fsync, rename). */
int sj_write_atomic(const char *path, const char *data, size_t n, SjErr *err);

/* mkdir -p. */
int sj_mkdir_p(const char *dir, SjErr *err);

/* Reads points.csv at path: its rows must be indices first .. end-1 in
 * order; fills st (initialised by the caller). header (may be NULL, room
 * SJ_PLAN_CSV_LINE) gets the header line. */
int sj_points_read(const char *path, const SjPlan *p, long first, long end, SjPlanStats *st, char *header,
                   SjErr *err);

/* The rows of points.csv past a checkpoint (*next, *bytes): every whole,
 * well-formed row that continues the index sequence (up to end) is kept;
 * *next and *bytes move past them. The file is not changed. */
int sj_points_recover(const char *path, const SjPlan *p, long end, long *next, long long *bytes, SjErr *err);

/* stats.csv and events.csv into dir. */
int sj_stats_write(const char *dir, const SjPlan *p, SjPlanStats *st, SjErr *err);

#endif
