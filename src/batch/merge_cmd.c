/* skipjet merge: shard folders of one plan joined into the points.csv,
 * stats.csv and events.csv that one run of the whole plan writes, after
 * checking that every index is there exactly once under one plan hash. */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <stdarg.h>
#include <unistd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lprogress.h"
#include "plan_csv.h"
#include "sweep.h"
#include "sweep_files.h"

#define MAX_SHARDS 100000

typedef struct Shard {
    char dir[4096];
    SjManifest m;
} Shard;

static int merr(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int merr(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "skipjet: merge: ");
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    return 1;
}

static int by_first(const void *a, const void *b)
{
    long x = ((const Shard *)a)->m.first, y = ((const Shard *)b)->m.first;
    return (x > y) - (x < y);
}

static int by_name(const struct dirent **a, const struct dirent **b)
{
    return strcmp((*a)->d_name, (*b)->d_name);
}

static int shard_dir(const struct dirent *d)
{
    return !strncmp(d->d_name, "shard-", 6);
}

/* the shard folders: those given, or the shard-* folders of the one given */
static int collect(int n, char **dirs, Shard **out, int *nout)
{
    Shard *s = NULL;
    int k = 0;
    char **names = dirs;
    struct dirent **ents = NULL;
    int nents = -1;
    if (n == 1) {
        nents = scandir(dirs[0], &ents, shard_dir, by_name);
        if (nents > 0) n = nents;
    }
    s = calloc((size_t)n, sizeof *s);
    if (!s) return merr("out of memory");
    for (int i = 0; i < n; i++) {
        if (nents > 0) snprintf(s[k].dir, sizeof s[k].dir, "%s/%s", dirs[0], ents[i]->d_name);
        else snprintf(s[k].dir, sizeof s[k].dir, "%s", names[i]);
        k++;
    }
    for (int i = 0; i < nents; i++) free(ents[i]);
    free(ents);
    *out = s;
    *nout = k;
    return 0;
}

/* one plan, each complete, every index exactly once */
static int check_shards(Shard *s, int n)
{
    for (int i = 0; i < n; i++) {
        SjErr e = {0};
        if (sj_manifest_read(s[i].dir, &s[i].m, &e)) return merr("%s", e.msg);
        if (strcmp(s[i].m.hash, s[0].m.hash) || s[i].m.points != s[0].m.points)
            return merr("%s and %s are runs of different plans (plan hash %s, %s): not merged", s[0].dir, s[i].dir,
                        s[0].m.hash, s[i].m.hash);
        if (!s[i].m.complete)
            return merr("%s is not complete (%ld of %ld points): finish it with skipjet sweep --resume", s[i].dir,
                        s[i].m.next - s[i].m.first, s[i].m.end - s[i].m.first);
    }
    qsort(s, (size_t)n, sizeof *s, by_first);
    long next = 0;
    for (int i = 0; i < n; i++) {
        if (s[i].m.first > next)
            return merr("points %ld .. %ld are missing (no shard given holds them; the plan has %ld)", next,
                        s[i].m.first - 1, s[0].m.points);
        if (s[i].m.first < next)
            return merr("%s (points %ld .. %ld) overlaps %s: point %ld would be there twice", s[i].dir, s[i].m.first,
                        s[i].m.end - 1, s[i - 1].dir, s[i].m.first);
        next = s[i].m.end;
    }
    if (next != s[0].m.points)
        return merr("points %ld .. %ld are missing (no shard given holds them)", next, s[0].m.points - 1);
    return 0;
}

/* points.csv of every shard, in order, into one file; each row's index checked */
static int join_points(const char *out, Shard *s, int n, SjlProgress *prog)
{
    char path[4200], tmp[4300];
    snprintf(path, sizeof path, "%s/points.csv", out);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *w = fopen(tmp, "w");
    if (!w) return merr("cannot write %s: %s", path, strerror(errno));
    char *line = NULL, first_header[SJ_PLAN_CSV_LINE] = "";
    size_t cap = 0;
    int rc = 0;
    long expect = 0;
    for (int i = 0; i < n && !rc; i++) {
        char in[4200];
        snprintf(in, sizeof in, "%s/points.csv", s[i].dir);
        FILE *r = fopen(in, "r");
        if (!r) {
            rc = merr("cannot read %s: %s", in, strerror(errno));
            break;
        }
        ssize_t len;
        long lineno = 0;
        while (!rc && (len = getline(&line, &cap, r)) > 0) {
            if (lineno++ == 0) {
                if (i == 0) snprintf(first_header, sizeof first_header, "%s", line), fputs(line, w);
                else if (strcmp(line, first_header)) rc = merr("%s: its header differs from %s's", in, s[0].dir);
                continue;
            }
            if (line[len - 1] != '\n' || strtol(line, NULL, 10) != expect)
                rc = merr("%s:%ld: expected the row of point %ld", in, lineno, expect);
            else if (fwrite(line, 1, (size_t)len, w) != (size_t)len)
                rc = merr("cannot write %s: %s", path, strerror(errno));
            expect++;
            if (expect % 4096 == 0) sjl_progress_update(prog, expect);
        }
        if (!rc && expect != s[i].m.end) rc = merr("%s: %ld rows where the manifest says %ld", in, expect - s[i].m.first, s[i].m.end - s[i].m.first);
        fclose(r);
    }
    free(line);
    if (fflush(w) != 0 || fsync(fileno(w)) != 0) rc = rc ? rc : merr("cannot write %s: %s", path, strerror(errno));
    if (fclose(w) != 0 && !rc) rc = merr("cannot write %s: %s", path, strerror(errno));
    if (!rc && rename(tmp, path) != 0) rc = merr("cannot write %s: %s", path, strerror(errno));
    if (rc) remove(tmp);
    return rc;
}

static int merge(const char *out, Shard *s, int n, int quiet)
{
    if (check_shards(s, n)) return 1;
    SjErr e = {0};
    if (sj_mkdir_p(out, &e)) return merr("%s", e.msg);
    SjlProgress prog;
    sjl_progress_start(&prog, "merge", s[0].m.points, 0, quiet ? 0 : -1);
    if (join_points(out, s, n, &prog)) return 1;
    SjPlan p;
    if (sj_manifest_shape(&s[0].m, &p, &e)) return merr("%s: %s", s[0].dir, e.msg);
    SjPlanStats st;
    sj_plan_stats_init(&st, &p, 0);
    char path[4200];
    snprintf(path, sizeof path, "%s/points.csv", out);
    int rc = sj_points_read(path, &p, 0, p.n, &st, NULL, &e);
    if (!rc) rc = sj_stats_write(out, &p, &st, &e);
    SjManifest m = s[0].m;
    m.shard_k = m.shard_n = 1;
    m.first = m.next = 0;
    m.end = m.points;
    m.failed = st.failed;
    m.complete = 1;
    m.merged_from = n;
    FILE *f = fopen(path, "r");
    if (f) fseek(f, 0, SEEK_END), m.bytes = ftell(f), fclose(f);
    if (!rc) rc = sj_manifest_write(out, &m, 1, &e);
    sj_plan_stats_free(&st);
    sjl_progress_end(&prog, m.points);
    if (rc) return merr("%s", e.msg);
    if (!quiet)
        fprintf(stderr, "skipjet: merge: %s: %ld points from %d shards (%ld failed)\n", out, m.points, n, m.failed);
    return 0;
}

int sj_cmd_merge(int argc, char **argv)
{
    const char *out = NULL;
    int quiet = 0, n = 0;
    char **dirs = calloc((size_t)argc, sizeof *dirs);
    if (!dirs) return merr("out of memory");
    for (int i = 2; i < argc; i++) {
        if (!strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
        else if (!strcmp(argv[i], "--quiet") || !strcmp(argv[i], "-q")) quiet = 1;
        else if (argv[i][0] == '-') {
            free(dirs);
            fprintf(stderr, "skipjet: merge: unknown option %s\n%s", argv[i], sj_sweep_usage);
            return 2;
        } else dirs[n++] = argv[i];
    }
    if (n == 0 || n > MAX_SHARDS) {
        free(dirs);
        fprintf(stderr, "skipjet: merge: shard folders are needed (or one folder holding shard-* folders)\n%s",
                sj_sweep_usage);
        return 2;
    }
    if (!out && n > 1) {
        free(dirs);
        fprintf(stderr, "skipjet: merge: --out DIR is needed with several shard folders\n%s", sj_sweep_usage);
        return 2;
    }
    if (!out) out = dirs[0];
    Shard *s = NULL;
    int ns = 0;
    int rc = collect(n, dirs, &s, &ns);
    free(dirs);
    if (rc) return rc;
    rc = merge(out, s, ns, quiet);
    free(s);
    return rc;
}
