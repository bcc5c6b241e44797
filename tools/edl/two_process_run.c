/* SPDX-License-Identifier: Apache-2.0
 *
 * Two-process run (see two_process_run.h): starts edl-plant and edl-fsw (with the same bus
 * options, the CAN log to the plant only) from the folder of
 * the running edl, forwards every line they print with a "[plant] " / "[fsw] " prefix
 * (stdout to stdout, stderr to stderr; a carriage-return progress line stays one line), waits
 * for both and reports each exit status. After the plant has exited the FSW gets a grace
 * period to see the Stop, then SIGTERM, then SIGKILL: edl never hangs on a stuck child.
 */
#define _POSIX_C_SOURCE 200809L

#include "two_process_run.h"

#include <errno.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "run_common.h"
#include "run_realtime.h"

#define FSW_GRACE_MS                                                                               \
    10000 /* after the plant exits: time for the FSW to see Stop and exit (a                       \
           * loaded CI machine under ASan took more than 3 s) */
#define KILL_GRACE_MS 2000

typedef struct {
    int fd;
    FILE *to;
    const char *prefix;
    char line[1024];
    size_t len;
} stream_t;

typedef struct {
    const char *name;
    pid_t pid;
    bool exited;
    int status;
    stream_t out, err;
} child_t;

static int64_t now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

int two_process_exe_dir(char *dir, size_t len)
{
    ssize_t n = readlink("/proc/self/exe", dir, len - 1u);
    if (n <= 0) {
        return -1;
    }
    dir[n] = '\0';
    char *slash = strrchr(dir, '/');
    if (slash == NULL) {
        return -1;
    }
    *slash = '\0';
    return 0;
}

static void flush_line(stream_t *s, char end)
{
    fprintf(s->to, "%s%.*s%c", s->prefix, (int)s->len, s->line, end);
    fflush(s->to);
    s->len = 0u;
}

/* Reads what is there; 0 at end of file. */
static int forward(stream_t *s)
{
    char buf[512];
    ssize_t n = read(s->fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) {
        return 1;
    }
    if (n <= 0) {
        if (s->len > 0u) {
            flush_line(s, '\n');
        }
        close(s->fd);
        s->fd = -1;
        return 0;
    }
    for (ssize_t i = 0; i < n; i++) {
        if (buf[i] == '\n' || buf[i] == '\r') {
            flush_line(s, buf[i]);
        } else {
            if (s->len == sizeof s->line) {
                flush_line(s, '\n');
            }
            s->line[s->len++] = buf[i];
        }
    }
    return 1;
}

static int start(child_t *c, const char *path, char *const argv[])
{
    int out[2], err[2];
    if (pipe(out) != 0 || pipe(err) != 0) {
        return -1;
    }
    c->pid = fork();
    if (c->pid < 0) {
        return -1;
    }
    if (c->pid == 0) {
        signal(SIGINT, SIG_DFL);
        dup2(out[1], STDOUT_FILENO);
        dup2(err[1], STDERR_FILENO);
        close(out[0]);
        close(out[1]);
        close(err[0]);
        close(err[1]);
        execvp(path, argv); /* a path, or a program on $PATH (QEMU) */
        fprintf(stderr, "cannot start %s: %s\n", path, strerror(errno));
        _exit(127);
    }
    close(out[1]);
    close(err[1]);
    c->out.fd = out[0];
    c->err.fd = err[0];
    return 0;
}

static void reap(child_t *c)
{
    if (!c->exited && waitpid(c->pid, &c->status, WNOHANG) == c->pid) {
        c->exited = true;
    }
}

static int exit_code_of(const child_t *c)
{
    if (WIFEXITED(c->status)) {
        return WEXITSTATUS(c->status);
    }
    return -1;
}

static void describe(const child_t *c, char *text, size_t len)
{
    if (WIFEXITED(c->status)) {
        snprintf(text, len, "%s exited with status %d", c->name, WEXITSTATUS(c->status));
    } else if (WIFSIGNALED(c->status)) {
        snprintf(text, len, "%s was killed by signal %d (%s)", c->name, WTERMSIG(c->status),
                 strsignal(WTERMSIG(c->status)));
    } else {
        snprintf(text, len, "%s ended with wait status %d", c->name, c->status);
    }
}

/* Forwards output until both children have exited and their pipes are drained. */
static void supervise(child_t *plant, child_t *fsw)
{
    child_t *kids[2] = {plant, fsw};
    int64_t plant_exit_ms = -1;
    int signals_sent = 0;
    for (;;) {
        struct pollfd pfd[4];
        stream_t *streams[4];
        nfds_t n = 0u;
        for (int k = 0; k < 2; k++) {
            stream_t *s2[2] = {&kids[k]->out, &kids[k]->err};
            for (int j = 0; j < 2; j++) {
                if (s2[j]->fd >= 0) {
                    pfd[n].fd = s2[j]->fd;
                    pfd[n].events = POLLIN;
                    streams[n++] = s2[j];
                }
            }
        }
        reap(plant);
        reap(fsw);
        if (n == 0u && plant->exited && fsw->exited) {
            return;
        }
        if (plant->exited && plant_exit_ms < 0) {
            plant_exit_ms = now_ms();
        }
        if (plant->exited && !fsw->exited) {
            int64_t since = now_ms() - plant_exit_ms;
            if (signals_sent == 0 && since > FSW_GRACE_MS) {
                kill(fsw->pid, SIGTERM);
                signals_sent = 1;
            } else if (signals_sent == 1 && since > FSW_GRACE_MS + KILL_GRACE_MS) {
                kill(fsw->pid, SIGKILL);
                signals_sent = 2;
            }
        }
        if (n == 0u) { /* pipes closed, a child still to be reaped */
            struct timespec pause = {0, 20000000L};
            nanosleep(&pause, NULL);
            continue;
        }
        int ready = poll(pfd, n, 50);
        for (nfds_t i = 0u; ready > 0 && i < n; i++) {
            if (pfd[i].revents != 0) {
                (void)forward(streams[i]);
            }
        }
    }
}

/* qemu-system-arm on the AN500 board: the image with semihosting (its exit status is QEMU's),
 * UART0 on a socket chardev at serial_path (the plant connects), UART1 (the console) to stdout.
 * Returns argc; storage must outlive argv. */
static int m7_argv(const two_process_options_t *opt, char **argv, char storage[][PATH_MAX + 64])
{
    snprintf(storage[0], sizeof storage[0], "socket,id=line,path=%s,server=on,wait=off",
             opt->bus->serial_path);
    snprintf(storage[1], sizeof storage[1], "%s", opt->m7_image);
    char *const args[] = {"qemu-system-arm",
                          "-M",
                          "mps2-an500",
                          "-display",
                          "none",
                          "-monitor",
                          "none",
                          "-semihosting-config",
                          "enable=on,target=native",
                          "-kernel",
                          storage[1],
                          "-chardev",
                          storage[0],
                          "-serial",
                          "chardev:line",
                          "-chardev",
                          "file,id=console,path=/dev/stdout",
                          "-serial",
                          "chardev:console"};
    int n = (int)(sizeof args / sizeof args[0]);
    memcpy(argv, args, sizeof args);
    argv[n] = NULL;
    return n;
}

int two_process_run(const two_process_options_t *opt)
{
    char dir[PATH_MAX], plant_path[PATH_MAX + 16], fsw_path[PATH_MAX + 16];
    if (two_process_exe_dir(dir, sizeof dir) != 0) {
        fputs("edl: cannot find the folder of this executable\n", stderr);
        return EXIT_RUN_FAILED;
    }
    snprintf(plant_path, sizeof plant_path, "%s/edl-plant", dir);
    snprintf(fsw_path, sizeof fsw_path, "%s/edl-fsw", dir);
    char m7_store[2][PATH_MAX + 64];
    char run_id[16], plant_store[3][32], fsw_store[3][32];
    snprintf(run_id, sizeof run_id, "%u", opt->run_id);
    char *plant_argv[32] = {plant_path,
                            (char *)opt->scenario,
                            "--out",
                            (char *)opt->out_dir,
                            "--run-id",
                            run_id,
                            opt->progress ? "--progress" : "--quiet"};
    char *fsw_argv[24] = {fsw_path, "--run-id", run_id, "--quiet"};
    char plant_rt[3][32], fsw_rt[3][32], timing[PATH_MAX];
    int pn = cli_bus_args(opt->bus, true, plant_argv, 7, plant_store);
    int fn = cli_bus_args(opt->bus, false, fsw_argv, 4, fsw_store);
    pn = cli_rt_args(opt->rt, plant_argv, pn, plant_rt);
    fn = cli_rt_args(opt->rt, fsw_argv, fn, fsw_rt);
    if (opt->rt->realtime) {
        snprintf(timing, sizeof timing, "%s/%s", opt->out_dir, RUN_TIMING_FSW_FILE);
        fsw_argv[fn++] = "--timing-json";
        fsw_argv[fn++] = timing;
    }
    char pace[32];
    if (opt->pace > 0.0) {
        snprintf(pace, sizeof pace, "%.17g", opt->pace);
        plant_argv[pn++] = "--pace";
        plant_argv[pn++] = pace;
    }
    char wait[32];
    if (opt->display_wait_ns > 0) {
        snprintf(wait, sizeof wait, "%.17g", (double)opt->display_wait_ns * 1e-9);
        plant_argv[pn++] = "--wait-display";
        plant_argv[pn++] = wait;
    }
    if (opt->faults != NULL) {
        plant_argv[pn++] = "--faults";
        plant_argv[pn++] = (char *)opt->faults;
    }
    if (opt->record != NULL) {
        plant_argv[pn++] = "--record";
        plant_argv[pn++] = (char *)opt->record;
    }
    plant_argv[pn] = NULL;
    fsw_argv[fn] = NULL;
    if (opt->m7_image != NULL) {
        m7_argv(opt, fsw_argv, m7_store);
        snprintf(fsw_path, sizeof fsw_path, "%s", fsw_argv[0]);
    }
    child_t plant = {
        "plant", -1, false, 0, {-1, stdout, "[plant] ", "", 0u}, {-1, stderr, "[plant] ", "", 0u}};
    child_t fsw = {
        "fsw", -1, false, 0, {-1, stdout, "[fsw]   ", "", 0u}, {-1, stderr, "[fsw]   ", "", 0u}};
    struct sigaction ignore, old_int;
    memset(&ignore, 0, sizeof ignore);
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGINT, &ignore, &old_int); /* Ctrl-C reaches the children; edl reports */
    if (start(&fsw, fsw_path, fsw_argv) != 0 || start(&plant, plant_path, plant_argv) != 0) {
        fprintf(stderr, "edl: cannot start the plant and FSW processes: %s\n", strerror(errno));
        if (fsw.pid > 0) {
            kill(fsw.pid, SIGTERM);
            waitpid(fsw.pid, NULL, 0);
        }
        sigaction(SIGINT, &old_int, NULL);
        return EXIT_RUN_FAILED;
    }
    fflush(stdout);
    supervise(&plant, &fsw);
    sigaction(SIGINT, &old_int, NULL);
    char p_text[96], f_text[96];
    describe(&plant, p_text, sizeof p_text);
    describe(&fsw, f_text, sizeof f_text);
    int p_code = exit_code_of(&plant), f_code = exit_code_of(&fsw);
    bool ok = p_code == 0 && f_code == 0;
    char where[64];
    cli_bus_describe(opt->bus, where, sizeof where);
    fprintf(ok ? stdout : stderr, "edl: %s; %s (%s, run %u)\n", p_text, f_text, where, opt->run_id);
    if (p_code == EXIT_BAD_INPUT) {
        return EXIT_BAD_INPUT;
    }
    return ok ? 0 : EXIT_RUN_FAILED;
}
