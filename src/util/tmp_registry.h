/* Temporary paths that must not outlive the program: a fixed table that
 * exit and the SIGTERM/SIGHUP handler read. Publish a path before creating
 * it, unpublish it once it is renamed or removed. While any path is
 * published, SIGTERM and SIGHUP (only where they have their default action)
 * remove every published path of this process, then end the program by the
 * same signal; at exit the remaining ones are removed too. A program that
 * installs its own handlers for them calls sj_tmp_remove_all() there, or
 * leaves it to exit. */
#ifndef SJ_TMP_REGISTRY_H
#define SJ_TMP_REGISTRY_H

#define SJ_TMP_PATH_MAX 1100

/* Returns a slot (>= 0), or -1 when the table is full (the caller may go
 * on: the path is then only removed by the caller). is_dir: a flat folder
 * whose files are removed with it. Thread-safe. */
int sj_tmp_publish(const char *path, int is_dir);

/* Forgets the slot (the path itself is left alone); -1 is ignored. */
void sj_tmp_unpublish(int slot);

/* Removes every published path of this process. Async-signal-safe. */
void sj_tmp_remove_all(void);

#endif
