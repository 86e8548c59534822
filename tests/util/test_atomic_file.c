/* Whole-or-nothing writes (src/util/atomic_file.c): modes from the umask
 * or the existing file, symlinks written through, non-regular targets
 * written in place, and no temporary file left by an error, an abort,
 * SIGTERM or SIGHUP. */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "atomic_file.h"
#include "tap.h"

static char dir[] = "/tmp/skipjet-afile-XXXXXX";

static const char *at(const char *name)
{
    static char buf[4][512];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

static char *slurp(const char *path)
{
    static char buf[4096];
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return buf;
}

/* number of temporary files left in the test folder */
static int leftovers(void)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)) != NULL)
        if (strstr(e->d_name, ".sjtmp")) n++;
    if (d) closedir(d);
    return n;
}

static mode_t mode_of(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0 ? st.st_mode : 0;
}

static void test_modes(void)
{
    SjErr err = {0};
    mode_t old = umask(022);
    int rc = sj_write_file(at("new.csv"), "a,b\n", 4, &err);
    tap_ok(rc == SJ_OK && (mode_of(at("new.csv")) & 0777) == 0644,
           "a new file under umask 022 is 0644 (got %o)", mode_of(at("new.csv")) & 0777);
    umask(027);
    sj_write_file(at("new2.csv"), "x", 1, &err);
    tap_ok((mode_of(at("new2.csv")) & 0777) == 0640, "under umask 027 it is 0640 (got %o)",
           mode_of(at("new2.csv")) & 0777);
    umask(022);
    chmod(at("new.csv"), 0600);
    rc = sj_write_file(at("new.csv"), "c,d\n", 4, &err);
    tap_ok(rc == SJ_OK && (mode_of(at("new.csv")) & 0777) == 0600 && !strcmp(slurp(at("new.csv")), "c,d\n"),
           "a 0600 file stays 0600 when it is rewritten (got %o)", mode_of(at("new.csv")) & 0777);
    chmod(at("new.csv"), 0755);
    sj_write_file(at("new.csv"), "e", 1, &err);
    tap_ok((mode_of(at("new.csv")) & 0777) == 0755, "so does a 0755 one (got %o)", mode_of(at("new.csv")) & 0777);
    umask(old);
}

static void test_symlinks(void)
{
    SjErr err = {0};
    sj_write_file(at("real.lua"), "old", 3, &err);
    if (symlink("real.lua", at("link.lua")) != 0) tap_diag("symlink: %s", strerror(errno));
    int rc = sj_write_file(at("link.lua"), "new", 3, &err);
    tap_ok(rc == SJ_OK && S_ISLNK(mode_of(at("link.lua"))) && !strcmp(slurp(at("real.lua")), "new"),
           "a save to a symlink keeps the link and writes the file it names");
    if (symlink("chain.lua", at("link2.lua")) != 0 || symlink("real.lua", at("chain.lua")) != 0)
        tap_diag("symlink: %s", strerror(errno));
    sj_write_file(at("link2.lua"), "newer", 5, &err);
    tap_ok(S_ISLNK(mode_of(at("link2.lua"))) && S_ISLNK(mode_of(at("chain.lua"))) &&
               !strcmp(slurp(at("real.lua")), "newer"),
           "through a chain of two links");
    mkdir(at("sub"), 0755);
    if (symlink("sub/made.lua", at("dangling.lua")) != 0) tap_diag("symlink: %s", strerror(errno));
    rc = sj_write_file(at("dangling.lua"), "made", 4, &err);
    tap_ok(rc == SJ_OK && S_ISLNK(mode_of(at("dangling.lua"))) && S_ISREG(mode_of(at("sub/made.lua"))) &&
               !strcmp(slurp(at("sub/made.lua")), "made"),
           "a dangling link gets the file it names created behind it");
    if (symlink("loop2", at("loop1")) != 0 || symlink("loop1", at("loop2")) != 0) tap_diag("symlink failed");
    rc = sj_write_file(at("loop1"), "x", 1, &err);
    tap_ok(rc != SJ_OK && strstr(err.msg, "loop1") && S_ISLNK(mode_of(at("loop1"))), "a symlink loop fails: %s",
           err.msg);
    tap_ok(leftovers() == 0, "no temporary file is left");
}

static void test_in_place(void)
{
    SjErr err = {0};
    /* a FIFO: a reader gets the data, the FIFO stays */
    if (mkfifo(at("fifo"), 0644) != 0) tap_diag("mkfifo: %s", strerror(errno));
    for (int need_path = 0; need_path < 2; need_path++) {
        int pfd[2];
        if (pipe(pfd) != 0) return;
        pid_t pid = fork();
        if (pid == 0) {
            close(pfd[0]);
            FILE *f = fopen(at("fifo"), "r");
            char buf[64] = "";
            size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
            if (write(pfd[1], buf, n) < 0) _exit(1);
            _exit(0);
        }
        close(pfd[1]);
        SjAtomicFile af;
        int rc = sj_afile_open(&af, at("fifo"), need_path ? SJ_AFILE_NEED_PATH : 0, &err);
        if (rc == SJ_OK && need_path) {
            /* another program writes the file by its name */
            FILE *g = fopen(af.tmp, "w");
            if (g) fputs("by name", g), fclose(g);
        } else if (rc == SJ_OK) {
            rc = sj_afile_write(&af, "in place", 8, &err);
        }
        if (rc == SJ_OK) rc = sj_afile_commit(&af, &err);
        char got[64] = "";
        ssize_t n = read(pfd[0], got, sizeof got - 1);
        got[n > 0 ? n : 0] = '\0';
        close(pfd[0]);
        waitpid(pid, NULL, 0);
        tap_ok(rc == SJ_OK && S_ISFIFO(mode_of(at("fifo"))) && !strcmp(got, need_path ? "by name" : "in place"),
               "a FIFO is written in place%s, not replaced (read \"%s\")", need_path ? " from a named file" : "", got);
    }
    /* a device that fails: the error is reported, the node stays */
    int rc = sj_write_file("/dev/full", "x", 1, &err);
    struct stat st;
    tap_ok(rc != SJ_OK && strstr(err.msg, "No space left") && stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode),
           "/dev/full: written in place, the error reported: %s", err.msg);
    /* /dev/stdout redirected to a regular file: appended to, not replaced */
    int fd = open(at("out.txt"), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    struct stat before, after;
    fstat(fd, &before);
    pid_t pid = fork();
    if (pid == 0) {
        dup2(fd, 1);
        if (write(1, "first\n", 6) != 6) _exit(2);
        SjErr e2;
        _exit(sj_write_file("/dev/stdout", "csv\n", 4, &e2) == SJ_OK ? 0 : 1);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    close(fd);
    stat(at("out.txt"), &after);
    tap_ok(WIFEXITED(status) && WEXITSTATUS(status) == 0 && before.st_ino == after.st_ino &&
               !strcmp(slurp(at("out.txt")), "first\ncsv\n"),
           "/dev/stdout redirected to a file is appended to, the file kept");
    tap_ok(leftovers() == 0, "no temporary file is left");
}

static void test_errors(void)
{
    SjErr err = {0};
    int rc = sj_write_file(at("missing/x.csv"), "x", 1, &err);
    tap_ok(rc == SJ_EIO && strstr(err.msg, "missing/x.csv"), "a missing folder: %s", err.msg);
    rc = sj_write_file(dir, "x", 1, &err);
    tap_ok(rc != SJ_OK && strstr(err.msg, "Is a directory"), "a folder as the target: %s", err.msg);
    SjAtomicFile af;
    sj_write_file(at("kept.csv"), "kept", 4, &err);
    sj_afile_open(&af, at("kept.csv"), 0, &err);
    sj_afile_write(&af, "half", 4, &err);
    sj_afile_abort(&af);
    tap_ok(leftovers() == 0 && !strcmp(slurp(at("kept.csv")), "kept"), "an abort leaves the old file and no temporary");
    /* the rename fails: the target became a folder meanwhile */
    sj_afile_open(&af, at("gone.csv"), 0, &err);
    sj_afile_write(&af, "x", 1, &err);
    mkdir(at("gone.csv"), 0755);
    mkdir(at("gone.csv/x"), 0755);
    rc = sj_afile_commit(&af, &err);
    tap_ok(rc == SJ_EIO && leftovers() == 0, "a failed rename removes the temporary file: %s", err.msg);
}

/* a child that dies by sig in the middle of a write */
static void test_signal(int sig, const char *name)
{
    SjErr err = {0};
    sj_write_file(at("sig.csv"), "old", 3, &err);
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        SjAtomicFile af;
        if (sj_afile_open(&af, at("sig.csv"), 0, &err) != SJ_OK) _exit(3);
        sj_afile_write(&af, "half", 4, &err);
        raise(sig);
        _exit(4);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    tap_ok(WIFSIGNALED(status) && WTERMSIG(status) == sig && leftovers() == 0 && !strcmp(slurp(at("sig.csv")), "old"),
           "%s during a write: the program ends by %s, no temporary file is left, the old file stays", name, name);
}

int main(void)
{
    /* a run under nohup inherits SIGHUP ignored, which the helper rightly
     * leaves alone: start from the default actions this test is about */
    signal(SIGHUP, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    if (!mkdtemp(dir)) return 1;
    test_modes();
    test_symlinks();
    test_in_place();
    test_errors();
    test_signal(SIGTERM, "SIGTERM");
    test_signal(SIGHUP, "SIGHUP");
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) tap_diag("could not remove %s", dir);
    return tap_done();
}
