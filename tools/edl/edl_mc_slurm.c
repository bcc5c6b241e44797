/* SPDX-License-Identifier: Apache-2.0
 *
 * Slurm scripts for a campaign (see edl_mc_slurm.h). Paths in the scripts: this edl's own
 * (/proc/self/exe), the working directory it was started in (the scenario and dispersion
 * paths are taken from there, as given), and EDL_DATA_DIR when it is set.
 */
#define _POSIX_C_SOURCE 200809L

#include "edl_mc_slurm.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define PATH_TEXT 1024

static int open_script(const char *dir, const char *name, FILE **f, char *err, size_t len)
{
    char path[PATH_TEXT];
    int w = snprintf(path, sizeof path, "%s/slurm/%s", dir, name);
    *f = w > 0 && (size_t)w < sizeof path ? fopen(path, "w") : NULL;
    if (*f == NULL) {
        snprintf(err, len, "%s: cannot write: %s", path, strerror(errno));
        return -1;
    }
    return chmod(path, 0755) == 0 ? 0 : -1;
}

static void preamble(FILE *f, const char *cwd)
{
    const char *data = getenv("EDL_DATA_DIR");
    fprintf(f, "# SPDX-License-Identifier: Apache-2.0\n");
    fprintf(f, "# Written by edl mc --emit-slurm (docs/monte-carlo.md).\n");
    fprintf(f, "set -euo pipefail\ncd '%s'\n", cwd);
    if (data != NULL && data[0] != '\0') {
        fprintf(f, "export EDL_DATA_DIR='%s'\n", data);
    }
}

static int write_trials(const mc_campaign_t *c, const char *dir, const char *edl, const char *cwd,
                        uint32_t shards, uint32_t jobs, char *err, size_t len)
{
    FILE *f;
    if (open_script(dir, "trials.sbatch", &f, err, len) != 0) {
        return -1;
    }
    uint32_t per = (c->trials + shards - 1u) / shards;
    fprintf(f, "#!/bin/bash\n#SBATCH --job-name=edl-mc-%s\n#SBATCH --array=0-%u\n", c->name,
            (c->trials + per - 1u) / per - 1u);
    fprintf(f, "#SBATCH --cpus-per-task=%u\n#SBATCH --output=%s/slurm/task-%%a.log\n", jobs, dir);
    preamble(f, cwd);
    fprintf(f, "a=$((SLURM_ARRAY_TASK_ID * %u))\nb=$((a + %u))\n", per, per);
    fprintf(f, "if [ \"$b\" -gt %u ]; then b=%u; fi\n", c->trials, c->trials);
    fprintf(f, "resume=\nif [ -f '%s'/shard-$a/manifest.json ]; then resume=--resume; fi\n", dir);
    fprintf(f, "exec '%s' mc '%s' --dispersions '%s' --trials %u --seed %u --jobs %u \\\n", edl,
            c->opt.scenario, c->opt.dispersions, c->trials, c->seed, jobs);
    fprintf(f, "  --trial-range \"$a:$b\" --out '%s'/shard-$a --quiet $resume\n", dir);
    return fclose(f) == 0 ? 0 : -1;
}

static int write_merge_and_submit(const char *dir, const char *edl, const char *cwd, char *err,
                                  size_t len)
{
    FILE *f;
    if (open_script(dir, "merge.sbatch", &f, err, len) != 0) {
        return -1;
    }
    fprintf(f, "#!/bin/bash\n#SBATCH --job-name=edl-mc-merge\n");
    fprintf(f, "#SBATCH --output=%s/slurm/merge.log\n", dir);
    preamble(f, cwd);
    fprintf(f, "exec '%s' mc --merge '%s'\n", edl, dir);
    if (fclose(f) != 0 || open_script(dir, "submit.sh", &f, err, len) != 0) {
        return -1;
    }
    fprintf(f, "#!/bin/bash\n");
    preamble(f, cwd);
    fprintf(f, "array=$(sbatch --parsable '%s/slurm/trials.sbatch')\n", dir);
    fprintf(f,
            "merge=$(sbatch --parsable --dependency=afterok:\"${array%%%%;*}\" "
            "'%s/slurm/merge.sbatch')\n",
            dir);
    fprintf(f, "echo \"trials: job array $array; merge: job $merge\"\n");
    return fclose(f) == 0 ? 0 : -1;
}

int edl_mc_emit_slurm(const mc_campaign_t *c, const char *dir, uint32_t shards, uint32_t jobs,
                      char *err, size_t len)
{
    char edl[PATH_TEXT], cwd[PATH_TEXT], sub[PATH_TEXT], abs_dir[PATH_TEXT];
    ssize_t n = readlink("/proc/self/exe", edl, sizeof edl - 1u);
    if (n <= 0 || getcwd(cwd, sizeof cwd) == NULL) {
        snprintf(err, len, "cannot find this program or the working directory: %s",
                 strerror(errno));
        return -1;
    }
    edl[n] = '\0';
    int a = snprintf(abs_dir, sizeof abs_dir, "%s%s%s", dir[0] == '/' ? "" : cwd,
                     dir[0] == '/' ? "" : "/", dir);
    int b = snprintf(sub, sizeof sub, "%s/slurm", abs_dir);
    if (a <= 0 || (size_t)a >= sizeof abs_dir || b <= 0 || (size_t)b >= sizeof sub) {
        snprintf(err, len, "%s: path too long", dir);
        return -1;
    }
    if ((mkdir(abs_dir, 0777) != 0 && errno != EEXIST) ||
        (mkdir(sub, 0777) != 0 && errno != EEXIST)) {
        snprintf(err, len, "%s: cannot create: %s", sub, strerror(errno));
        return -1;
    }
    if (write_trials(c, abs_dir, edl, cwd, shards, jobs, err, len) != 0 ||
        write_merge_and_submit(abs_dir, edl, cwd, err, len) != 0) {
        if (err[0] == '\0') {
            snprintf(err, len, "%s: cannot write the scripts", sub);
        }
        return -1;
    }
    return 0;
}
