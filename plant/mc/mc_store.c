/* SPDX-License-Identifier: Apache-2.0
 *
 * Campaign directories (see mc_store.h). Appends use O_APPEND and one write() per file per
 * trial; the manifest is written to a temporary file and renamed.
 */
#define _POSIX_C_SOURCE 200809L

#include "mc_store.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cjson/cJSON.h>
#include <dirent.h>

#include "crc32.h"

#define MANIFEST_FORMAT 1

void mc_config_hash(uint32_t scenario_crc, uint32_t dispersions_crc, uint32_t seed, char out[9])
{
    char text[128];
    int n = snprintf(text, sizeof text, "edl-mc 1 %s %08x %08x %u", EDL_VERSION, scenario_crc,
                     dispersions_crc, seed);
    snprintf(out, 9, "%08x", crc32_compute(text, (size_t)n));
}

static void path_of(const mc_store_t *s, const char *name, char *out, size_t n)
{
    snprintf(out, n, "%s/%s", s->info.dir, name);
}

/* ---- the manifest ---- */

int mc_manifest_write(const mc_store_info_t *in, char *err, size_t len)
{
    cJSON *m = cJSON_CreateObject();
    cJSON_AddNumberToObject(m, "format", MANIFEST_FORMAT);
    cJSON_AddStringToObject(m, "config_hash", in->config_hash);
    cJSON_AddStringToObject(m, "version", EDL_VERSION);
    cJSON_AddStringToObject(m, "scenario", in->scenario_path);
    cJSON_AddStringToObject(m, "dispersions", in->dispersions_path);
    cJSON_AddNumberToObject(m, "seed", in->seed);
    cJSON_AddNumberToObject(m, "trials", in->trials);
    cJSON_AddNumberToObject(m, "first", in->first);
    cJSON_AddNumberToObject(m, "end", in->end);
    cJSON_AddStringToObject(m, "header", in->header);
    char *text = cJSON_Print(m);
    cJSON_Delete(m);
    char path[640], tmp[660];
    snprintf(path, sizeof path, "%s/manifest.json", in->dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = text != NULL ? fopen(tmp, "w") : NULL;
    bool ok = f != NULL && fputs(text, f) >= 0 && fputc('\n', f) != EOF;
    ok = (f != NULL && fclose(f) == 0) && ok && rename(tmp, path) == 0;
    free(text);
    if (!ok) {
        snprintf(err, len, "%s: cannot write: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

static bool text_item(const cJSON *m, const char *key, char *dst, size_t n)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(m, key);
    return cJSON_IsString(v) && snprintf(dst, n, "%s", v->valuestring) < (int)n;
}

static bool u32_item(const cJSON *m, const char *key, uint32_t *dst)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(m, key);
    bool ok = cJSON_IsNumber(v) && v->valuedouble >= 0.0 && v->valuedouble <= 4294967295.0;
    *dst = ok ? (uint32_t)v->valuedouble : 0u;
    return ok;
}

int mc_manifest_read(const char *dir, mc_manifest_t *out)
{
    char path[640];
    snprintf(path, sizeof path, "%s/manifest.json", dir);
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        return -1;
    }
    char *buf = malloc(2u * MC_ROW_MAX + 8192u);
    size_t got = buf != NULL ? fread(buf, 1, 2u * MC_ROW_MAX + 8191u, f) : 0u;
    fclose(f);
    if (buf == NULL) {
        return -1;
    }
    buf[got] = '\0';
    cJSON *m = cJSON_Parse(buf);
    free(buf);
    bool ok = text_item(m, "config_hash", out->config_hash, sizeof out->config_hash) &&
              text_item(m, "scenario", out->scenario, sizeof out->scenario) &&
              text_item(m, "dispersions", out->dispersions, sizeof out->dispersions) &&
              text_item(m, "header", out->header, sizeof out->header) &&
              u32_item(m, "seed", &out->seed) && u32_item(m, "trials", &out->trials) &&
              u32_item(m, "first", &out->first) && u32_item(m, "end", &out->end);
    cJSON_Delete(m);
    return ok ? 0 : -1;
}

/* ---- the directory ---- */

/* Nothing in dir but our own lock file. */
static bool dir_empty(const char *dir)
{
    DIR *d = opendir(dir);
    if (d == NULL) {
        return true;
    }
    bool empty = true;
    for (struct dirent *e = readdir(d); e != NULL && empty; e = readdir(d)) {
        empty = strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0 ||
                strcmp(e->d_name, "lock") == 0;
    }
    closedir(d);
    return empty;
}

static int make_dirs(const char *dir, char *err, size_t len)
{
    char p[512];
    snprintf(p, sizeof p, "%s", dir);
    for (char *c = p + 1;; c++) {
        bool end = *c == '\0';
        if (*c == '/' || end) {
            *c = '\0';
            if (mkdir(p, 0777) != 0 && errno != EEXIST) {
                snprintf(err, len, "%s: cannot create: %s", p, strerror(errno));
                return -1;
            }
            if (end) {
                return 0;
            }
            *c = '/';
        }
    }
}

/* Whole trials in trials.csv after its header: rows ending in '\n' whose index (the first
 * field, read digit by digit across reads) runs on from first; *keep is the byte length that
 * holds them. */
static uint32_t whole_rows(int fd, size_t header_len, uint32_t first, uint32_t limit, off_t *keep)
{
    char buf[65536];
    uint32_t rows = 0u;
    off_t pos = (off_t)header_len;
    bool in_index = true, index_ok = true;
    unsigned long index = 0u;
    *keep = pos;
    for (ssize_t n = pread(fd, buf, sizeof buf, pos); n > 0 && rows < limit;
         n = pread(fd, buf, sizeof buf, pos)) {
        for (ssize_t i = 0; i < n && rows < limit; i++) {
            char c = buf[i];
            if (in_index && c >= '0' && c <= '9') {
                index = index * 10u + (unsigned long)(c - '0');
                index_ok = index_ok && index <= 0xFFFFFFFFul;
            } else if (in_index) {
                in_index = false;
                index_ok = index_ok && c == ',';
            }
            if (c == '\n') {
                if (!index_ok || index != (unsigned long)first + rows) {
                    return rows;
                }
                rows++;
                *keep = pos + i + 1;
                in_index = true;
                index_ok = true;
                index = 0u;
            }
        }
        pos += n;
    }
    return rows;
}

/* Cuts both files back to the trials they both hold whole. */
static int cut_back(mc_store_t *s, char *err, size_t len)
{
    struct stat st;
    if (fstat(s->traj_fd, &st) != 0 || st.st_size < (off_t)MC_TRAJ_HEADER_BYTES) {
        snprintf(err, len, "%s/traj.bin: missing or too short for a resume", s->info.dir);
        return -1;
    }
    uint32_t traj_rows = (uint32_t)((st.st_size - MC_TRAJ_HEADER_BYTES) / MC_TRAJ_RECORD_BYTES);
    off_t keep = 0;
    uint32_t rows = whole_rows(s->csv_fd, strlen(s->info.header), s->info.first, traj_rows, &keep);
    if (ftruncate(s->csv_fd, keep) != 0 ||
        ftruncate(s->traj_fd, (off_t)MC_TRAJ_HEADER_BYTES + (off_t)rows * MC_TRAJ_RECORD_BYTES) !=
            0) {
        snprintf(err, len, "%s: cannot cut back a partial trial: %s", s->info.dir, strerror(errno));
        return -1;
    }
    s->done = rows;
    return 0;
}

static int open_files(mc_store_t *s, bool fresh, char *err, size_t len)
{
    char csv[640], traj[640];
    path_of(s, "trials.csv", csv, sizeof csv);
    path_of(s, "traj.bin", traj, sizeof traj);
    int flags = O_RDWR | O_APPEND | O_CREAT | (fresh ? O_TRUNC : 0);
    s->csv_fd = open(csv, flags, 0666);
    s->traj_fd = open(traj, flags, 0666);
    if (s->csv_fd < 0 || s->traj_fd < 0) {
        snprintf(err, len, "%s: cannot open: %s", s->csv_fd < 0 ? csv : traj, strerror(errno));
        return -1;
    }
    if (!fresh) {
        return cut_back(s, err, len);
    }
    uint8_t head[MC_TRAJ_HEADER_BYTES];
    mc_traj_header(head);
    size_t hl = strlen(s->info.header);
    if (write(s->csv_fd, s->info.header, hl) != (ssize_t)hl ||
        write(s->traj_fd, head, sizeof head) != (ssize_t)sizeof head) {
        snprintf(err, len, "%s: cannot write: %s", s->info.dir, strerror(errno));
        return -1;
    }
    return 0;
}

/* An existing campaign in the directory: the same one (resume), or a refusal. */
static int check_existing(const mc_store_t *s, bool resume, bool *fresh, char *err, size_t len)
{
    mc_manifest_t *m = malloc(sizeof *m);
    if (m == NULL) {
        snprintf(err, len, "out of memory");
        return -1;
    }
    bool has_manifest = mc_manifest_read(s->info.dir, m) == 0;
    int rc = 0;
    *fresh = !has_manifest;
    if (!has_manifest && !dir_empty(s->info.dir)) {
        snprintf(err, len,
                 "%s: not empty and holds no campaign (no manifest.json): use another --out",
                 s->info.dir);
        rc = -1;
    } else if (has_manifest && strcmp(m->config_hash, s->info.config_hash) != 0) {
        snprintf(err, len,
                 "%s: holds another campaign (config hash %s, this one %s): use "
                 "another --out or remove it",
                 s->info.dir, m->config_hash, s->info.config_hash);
        rc = -1;
    } else if (has_manifest && !resume) {
        snprintf(err, len, "%s: already holds this campaign: --resume to go on with it",
                 s->info.dir);
        rc = -1;
    } else if (has_manifest &&
               (strcmp(m->header, s->info.header) != 0 || m->first != s->info.first)) {
        snprintf(err, len,
                 "%s: its columns or trial range differ from this build's (%s): "
                 "start a new campaign",
                 s->info.dir, m->first != s->info.first ? "first trial" : "trials.csv header");
        rc = -1;
    }
    free(m);
    return rc;
}

/* Takes the directory's lock (fcntl write lock on DIR/lock). */
static int lock_dir(mc_store_t *s, char *err, size_t len)
{
    char path[640];
    path_of(s, "lock", path, sizeof path);
    s->lock_fd = open(path, O_RDWR | O_CREAT, 0666);
    struct flock fl = {.l_type = F_WRLCK, .l_whence = SEEK_SET, .l_start = 0, .l_len = 0};
    if (s->lock_fd < 0) {
        snprintf(err, len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    if (fcntl(s->lock_fd, F_SETLK, &fl) != 0) {
        struct flock who = fl;
        int pid = fcntl(s->lock_fd, F_GETLK, &who) == 0 ? (int)who.l_pid : 0;
        snprintf(err, len, "%s: in use by another edl mc (pid %d)", s->info.dir, pid);
        return -1;
    }
    return 0;
}

int mc_store_open(mc_store_t *s, const mc_store_info_t *info, bool resume, char *err, size_t len)
{
    memset(s, 0, sizeof *s);
    s->info = *info;
    s->lock_fd = s->csv_fd = s->traj_fd = -1;
    bool fresh = true;
    if (make_dirs(info->dir, err, len) != 0 || lock_dir(s, err, len) != 0 ||
        check_existing(s, resume, &fresh, err, len) != 0) {
        mc_store_close(s);
        return -1;
    }
    if (open_files(s, fresh, err, len) != 0 || mc_manifest_write(&s->info, err, len) != 0) {
        mc_store_close(s);
        return -1;
    }
    return 0;
}

int mc_store_append(mc_store_t *s, const mc_record_t *rec, char *err, size_t len)
{
    if (rec->index != s->info.first + s->done) {
        snprintf(err, len, "trial %u arrived where trial %u belongs", rec->index,
                 s->info.first + s->done);
        return -1;
    }
    if (write(s->traj_fd, rec->traj, MC_TRAJ_RECORD_BYTES) != (ssize_t)MC_TRAJ_RECORD_BYTES ||
        write(s->csv_fd, rec->row, rec->row_len) != (ssize_t)rec->row_len) {
        snprintf(err, len, "%s: cannot append trial %u: %s", s->info.dir, rec->index,
                 strerror(errno));
        return -1;
    }
    s->done++;
    return 0;
}

void mc_store_close(mc_store_t *s)
{
    if (s->csv_fd >= 0) {
        close(s->csv_fd);
    }
    if (s->traj_fd >= 0) {
        close(s->traj_fd);
    }
    if (s->lock_fd >= 0) {
        close(s->lock_fd); /* releases the lock */
    }
    s->lock_fd = s->csv_fd = s->traj_fd = -1;
}
