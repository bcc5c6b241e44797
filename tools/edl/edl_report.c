/* SPDX-License-Identifier: Apache-2.0
 *
 * `edl report DIR` (see edl_report.h): forks /usr/bin/python3 on the report script of the
 * source tree's tools/plot (EDL_PLOT_DIR), waits for it and passes on its exit status.
 */
#define _POSIX_C_SOURCE 200809L

#include "edl_report.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "run_common.h"

#define PYTHON "/usr/bin/python3" /* Debian's, with python3-matplotlib and python3-numpy */

int edl_report_write(const char *dir, bool quiet)
{
    char manifest[1024], script[1024];
    struct stat st;
    snprintf(manifest, sizeof manifest, "%s/manifest.json", dir);
    bool campaign = stat(manifest, &st) == 0;
    snprintf(script, sizeof script, "%s/%s", EDL_PLOT_DIR,
             campaign ? "mc_report.py" : "run_report.py");
    pid_t pid = fork();
    if (pid == 0) {
        if (quiet) {
            int null = open("/dev/null", O_WRONLY);
            (void)dup2(null, STDOUT_FILENO);
        }
        execl(PYTHON, PYTHON, script, dir, (char *)NULL);
        fprintf(stderr, "edl report: cannot run %s: %s (scripts/bootstrap installs it)\n", PYTHON,
                strerror(errno));
        _exit(EXIT_RUN_FAILED);
    }
    int status = 0;
    if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) {
        fprintf(stderr, "edl report: %s did not run to its end\n", script);
        return EXIT_RUN_FAILED;
    }
    return WEXITSTATUS(status);
}

int edl_report_main(int argc, char **argv)
{
    if (argc != 2 || argv[1][0] == '-') {
        fputs("usage: edl report DIR\n"
              "  writes DIR/report.html and DIR/report/*.png: a campaign's (DIR holds\n"
              "  manifest.json) or a run's (trajectory.csv, fsw.csv, summary.json)\n",
              argc == 2 && strcmp(argv[1], "--help") == 0 ? stdout : stderr);
        return argc == 2 && strcmp(argv[1], "--help") == 0 ? 0 : EXIT_BAD_INPUT;
    }
    return edl_report_write(argv[1], false);
}
