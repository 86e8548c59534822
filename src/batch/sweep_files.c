#define _GNU_SOURCE
#include "sweep_files.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config.h"
#include "plan_csv.h"

void sj_manifest_from_plan(SjManifest *m, const SjPlan *p, const char *hash, const char *plan_path)
{
    memset(m, 0, sizeof *m);
    snprintf(m->version, sizeof m->version, "%s", SKIPJET_VERSION);
    snprintf(m->hash, sizeof m->hash, "%s", hash);
    snprintf(m->plan, sizeof m->plan, "%s", plan_path ? plan_path : "");
    m->points = p->n;
    m->seed = p->seed;
    m->shard_k = m->shard_n = 1;
    m->end = p->n;
    m->ninput = p->ninput;
    m->noutput = p->noutput;
    m->nevent = p->nevent;
    for (int j = 0; j < p->ninput; j++) snprintf(m->input[j], sizeof m->input[j], "%s", p->input[j].path);
    for (int k = 0; k < p->noutput; k++) snprintf(m->output[k], sizeof m->output[k], "%s", p->output[k].name);
    for (int e = 0; e < p->nevent; e++) snprintf(m->event[e], sizeof m->event[e], "%s", p->event[e].text);
}

static int write_atomic(const char *path, const char *data, size_t n, int sync, SjErr *err)
{
    char tmp[4096];
    if (snprintf(tmp, sizeof tmp, "%s.tmp", path) >= (int)sizeof tmp) return sj_err(err, SJ_EIO, "%s: path too long", path);
    int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return sj_err(err, SJ_EIO, "cannot write %s: %s", path, strerror(errno));
    size_t done = 0;
    while (done < n) {
        ssize_t w = write(fd, data + done, n - done);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            int e = errno;
            close(fd);
            unlink(tmp);
            return sj_err(err, SJ_EIO, "cannot write %s: %s", path, strerror(e));
        }
        done += (size_t)w;
    }
    if ((sync && fsync(fd) != 0) || close(fd) != 0 || rename(tmp, path) != 0) {
        int e = errno;
        unlink(tmp);
        return sj_err(err, SJ_EIO, "cannot write %s: %s", path, strerror(e));
    }
    return SJ_OK;
}

int sj_write_atomic(const char *path, const char *data, size_t n, SjErr *err)
{
    return write_atomic(path, data, n, 1, err);
}

int sj_mkdir_p(const char *dir, SjErr *err)
{
    char buf[4096];
    if (snprintf(buf, sizeof buf, "%s", dir) >= (int)sizeof buf) return sj_err(err, SJ_EIO, "%s: path too long", dir);
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/') continue;
        *p = 0;
        if (mkdir(buf, 0755) != 0 && errno != EEXIST) return sj_err(err, SJ_EIO, "cannot create %s: %s", buf, strerror(errno));
        *p = '/';
    }
    if (mkdir(buf, 0755) != 0 && errno != EEXIST) return sj_err(err, SJ_EIO, "cannot create %s: %s", buf, strerror(errno));
    struct stat st;
    if (stat(buf, &st) != 0 || !S_ISDIR(st.st_mode)) return sj_err(err, SJ_EIO, "%s: not a folder", dir);
    return SJ_OK;
}

/* {==== manifest ====} */

int sj_manifest_write(const char *dir, const SjManifest *m, int sync, SjErr *err)
{
    char buf[16384], path[4096];
    int n = snprintf(buf, sizeof buf,
                     "skipjet_sweep=1\nversion=%s\nplan_hash=%s\nplan=%s\npoints=%ld\nseed=%llu\nshard=%d/%d\n"
                     "first=%ld\nend=%ld\nnext=%ld\nbytes=%lld\nfailed=%ld\ncomplete=%d\nmerged_from=%d\n",
                     m->version, m->hash, m->plan, m->points, m->seed, m->shard_k, m->shard_n, m->first, m->end,
                     m->next, m->bytes, m->failed, m->complete, m->merged_from);
    for (int j = 0; j < m->ninput && n < (int)sizeof buf; j++) n += snprintf(buf + n, sizeof buf - (size_t)n, "input=%s\n", m->input[j]);
    for (int k = 0; k < m->noutput && n < (int)sizeof buf; k++) n += snprintf(buf + n, sizeof buf - (size_t)n, "output=%s\n", m->output[k]);
    for (int e = 0; e < m->nevent && n < (int)sizeof buf; e++) n += snprintf(buf + n, sizeof buf - (size_t)n, "event=%s\n", m->event[e]);
    if (n >= (int)sizeof buf) return sj_err(err, SJ_EIO, "manifest too long");
    snprintf(path, sizeof path, "%s/manifest", dir);
    return write_atomic(path, buf, (size_t)n, sync, err);
}

int sj_manifest_read(const char *dir, SjManifest *m, SjErr *err)
{
    char path[4096], line[1024];
    snprintf(path, sizeof path, "%s/manifest", dir);
    FILE *f = fopen(path, "r");
    if (!f) {
        if (errno == ENOENT) return sj_err(err, SJ_ENOTFOUND, "%s: no manifest (not a sweep's output folder)", dir);
        return sj_err(err, SJ_EIO, "cannot read %s: %s", path, strerror(errno));
    }
    memset(m, 0, sizeof *m);
    int magic = 0;
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\n")] = 0;
        char *eq = strchr(line, '=');
        if (!eq) continue;
        *eq = 0;
        const char *k = line, *v = eq + 1;
        if (!strcmp(k, "skipjet_sweep")) magic = 1;
        else if (!strcmp(k, "version")) snprintf(m->version, sizeof m->version, "%s", v);
        else if (!strcmp(k, "plan_hash")) snprintf(m->hash, sizeof m->hash, "%s", v);
        else if (!strcmp(k, "plan")) snprintf(m->plan, sizeof m->plan, "%s", v);
        else if (!strcmp(k, "points")) m->points = atol(v);
        else if (!strcmp(k, "seed")) m->seed = strtoull(v, NULL, 10);
        else if (!strcmp(k, "shard")) sscanf(v, "%d/%d", &m->shard_k, &m->shard_n);
        else if (!strcmp(k, "first")) m->first = atol(v);
        else if (!strcmp(k, "end")) m->end = atol(v);
        else if (!strcmp(k, "next")) m->next = atol(v);
        else if (!strcmp(k, "bytes")) m->bytes = atoll(v);
        else if (!strcmp(k, "failed")) m->failed = atol(v);
        else if (!strcmp(k, "complete")) m->complete = atoi(v);
        else if (!strcmp(k, "merged_from")) m->merged_from = atoi(v);
        else if (!strcmp(k, "input") && m->ninput < SJ_PLAN_MAX_INPUTS)
            snprintf(m->input[m->ninput++], sizeof m->input[0], "%s", v);
        else if (!strcmp(k, "output") && m->noutput < SJ_PLAN_MAX_OUTPUTS)
            snprintf(m->output[m->noutput++], sizeof m->output[0], "%s", v);
        else if (!strcmp(k, "event") && m->nevent < SJ_PLAN_MAX_EVENTS)
            snprintf(m->event[m->nevent++], sizeof m->event[0], "%s", v);
    }
    fclose(f);
    if (!magic || !m->hash[0] || m->points < 1 || m->noutput < 1)
        return sj_err(err, SJ_EINVAL, "%s: not a skipjet sweep manifest (or a damaged one)", path);
    return SJ_OK;
}

int sj_manifest_shape(const SjManifest *m, SjPlan *p, SjErr *err)
{
    SjScenario sc;
    sj_scenario_default(&sc);
    sj_plan_init(p, &sc);
    p->run = SJ_RUN_USER; /* outputs outside the summary are allowed, without units */
    p->n = m->points;
    static const double none = 0;
    int rc = 0;
    for (int j = 0; j < m->ninput && !rc; j++) rc = sj_plan_add_axis(p, m->input[j], &none, 1, err);
    for (int k = 0; k < m->noutput && !rc; k++) rc = sj_plan_add_output(p, m->output[k], err);
    for (int e = 0; e < m->nevent && !rc; e++) rc = sj_plan_add_event(p, m->event[e], err);
    return rc;
}

/* {==== points and statistics ====} */

int sj_points_read(const char *path, const SjPlan *p, long first, long end, SjPlanStats *st, char *header, SjErr *err)
{
    FILE *f = fopen(path, "r");
    if (!f) return sj_err(err, SJ_EIO, "cannot read %s: %s", path, strerror(errno));
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    long expect = first, lineno = 0;
    int rc = SJ_OK;
    void *rec = malloc(sj_plan_record_size(p));
    if (!rec) rc = sj_err(err, SJ_ENOMEM, "out of memory");
    while (!rc && (len = getline(&line, &cap, f)) > 0) {
        lineno++;
        if (lineno == 1) {
            if (header) snprintf(header, SJ_PLAN_CSV_LINE, "%s", line);
            continue;
        }
        long index;
        SjErr e = {0};
        if (len == 0 || line[len - 1] != '\n') rc = sj_err(err, SJ_EINVAL, "%s:%ld: a torn row (no end of line)", path, lineno);
        else if (sj_plan_csv_parse(p, line, (size_t)len, &index, rec, &e)) rc = sj_err(err, SJ_EINVAL, "%s:%ld: %s", path, lineno, e.msg);
        else if (index != expect)
            rc = sj_err(err, SJ_EINVAL, "%s:%ld: index %ld where %ld was expected", path, lineno, index, expect);
        else if (st && sj_plan_stats_add(st, p, rec)) rc = sj_err(err, SJ_ENOMEM, "out of memory for the statistics");
        else expect++;
    }
    if (!rc && ferror(f)) rc = sj_err(err, SJ_EIO, "cannot read %s: %s", path, strerror(errno));
    if (!rc && lineno == 0) rc = sj_err(err, SJ_EINVAL, "%s: empty (no header)", path);
    if (!rc && expect != end) rc = sj_err(err, SJ_EINVAL, "%s: rows %ld .. %ld where %ld .. %ld were expected", path, first, expect - 1, first, end - 1);
    free(rec);
    free(line);
    fclose(f);
    return rc;
}

int sj_points_recover(const char *path, const SjPlan *p, long end, long *next, long long *bytes, SjErr *err)
{
    FILE *f = fopen(path, "r");
    if (!f) return sj_err(err, SJ_EIO, "cannot read %s: %s", path, strerror(errno));
    if (fseeko(f, (off_t)*bytes, SEEK_SET) != 0) {
        fclose(f);
        return sj_err(err, SJ_EIO, "cannot read %s: %s", path, strerror(errno));
    }
    void *rec = malloc(sj_plan_record_size(p));
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    while (rec && *next < end && (len = getline(&line, &cap, f)) > 0) {
        long index;
        if (line[len - 1] != '\n' || sj_plan_csv_parse(p, line, (size_t)len, &index, rec, NULL) || index != *next) break;
        ++*next;
        *bytes += len;
    }
    free(line);
    free(rec);
    fclose(f);
    return rec ? SJ_OK : sj_err(err, SJ_ENOMEM, "out of memory");
}

int sj_stats_write(const char *dir, const SjPlan *p, SjPlanStats *st, SjErr *err)
{
    size_t cap = (size_t)(p->noutput + p->nevent + 2) * SJ_PLAN_CSV_LINE, n = 0;
    char *buf = malloc(cap), path[4096];
    if (!buf) return sj_err(err, SJ_ENOMEM, "out of memory");
    n += (size_t)snprintf(buf, cap, "%s", SJ_STATS_CSV_HEADER);
    for (int k = 0; k < p->noutput; k++) {
        SjOutputStats o;
        sj_plan_stats_output(st, k, &o);
        n += sj_plan_csv_stats_row(p, k, &o, buf + n, cap - n);
    }
    snprintf(path, sizeof path, "%s/stats.csv", dir);
    int rc = sj_write_atomic(path, buf, n, err);
    if (!rc) {
        n = (size_t)snprintf(buf, cap, "%s", SJ_EVENTS_CSV_HEADER);
        for (int e = 0; e < p->nevent; e++) n += sj_plan_csv_event_row(p, st, e, buf + n, cap - n);
        snprintf(path, sizeof path, "%s/events.csv", dir);
        rc = sj_write_atomic(path, buf, n, err);
    }
    free(buf);
    return rc;
}
