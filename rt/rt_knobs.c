/* SPDX-License-Identifier: Apache-2.0
 *
 * Real-time knobs (see rt_knobs.h).
 */
#define _GNU_SOURCE /* sched_setaffinity, CPU_SET */

#include "rt_knobs.h"

#include <errno.h>
#include <sched.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/prctl.h>

#define PREFAULT_STACK_BYTES (256u * 1024u)

static const char *const NAMES[RT_KNOB_COUNT] = {"mlockall", "sched_fifo", "affinity",
                                                 "timer_slack"};

const char *rt_knob_name(rt_knob_t k)
{
    return (unsigned)k < RT_KNOB_COUNT ? NAMES[k] : "?";
}

static void prefault_stack(void)
{
    volatile unsigned char stack[PREFAULT_STACK_BYTES];
    for (size_t i = 0u; i < sizeof stack; i += 4096u) {
        stack[i] = 0u;
    }
}

static void record(rt_knob_result_t *r, int rc)
{
    r->requested = true;
    r->granted = rc == 0;
    r->err = rc == 0 ? 0 : errno;
}

int rt_knobs_apply(const rt_knobs_request_t *req, rt_knobs_report_t *rep)
{
    memset(rep, 0, sizeof *rep);
    if (req->mlock) {
        record(&rep->knob[RT_KNOB_MLOCK], mlockall(MCL_CURRENT | MCL_FUTURE));
        if (rep->knob[RT_KNOB_MLOCK].granted) {
            prefault_stack();
        }
    }
    if (req->cpu >= 0) {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(req->cpu, &set);
        record(&rep->knob[RT_KNOB_AFFINITY], sched_setaffinity(0, sizeof set, &set));
    }
    if (req->timer_slack_ns > 0) {
        record(&rep->knob[RT_KNOB_SLACK],
               prctl(PR_SET_TIMERSLACK, (unsigned long)req->timer_slack_ns, 0, 0, 0));
    }
    if (req->fifo_priority > 0) {
        struct sched_param sp;
        memset(&sp, 0, sizeof sp);
        sp.sched_priority = req->fifo_priority;
        record(&rep->knob[RT_KNOB_FIFO], sched_setscheduler(0, SCHED_FIFO, &sp));
    }
    for (int k = 0; k < (int)RT_KNOB_COUNT; k++) {
        if (rep->knob[k].requested && !rep->knob[k].granted) {
            return -1;
        }
    }
    return 0;
}

void rt_knobs_print(const rt_knobs_request_t *req, const rt_knobs_report_t *rep, FILE *f)
{
    long arg[RT_KNOB_COUNT] = {0, req->fifo_priority, req->cpu, req->timer_slack_ns};
    for (int k = 0; k < (int)RT_KNOB_COUNT; k++) {
        const rt_knob_result_t *r = &rep->knob[k];
        if (!r->requested) {
            continue;
        }
        fprintf(f, "  %s", NAMES[k]);
        if (k != (int)RT_KNOB_MLOCK) {
            fprintf(f, " %ld", arg[k]);
        }
        if (r->granted) {
            fputs(": granted\n", f);
        } else {
            fprintf(f, ": refused (errno %d: %s)\n", r->err, strerror(r->err));
        }
    }
}

void rt_knobs_json(const rt_knobs_report_t *rep, FILE *f)
{
    fputc('{', f);
    for (int k = 0; k < (int)RT_KNOB_COUNT; k++) {
        const rt_knob_result_t *r = &rep->knob[k];
        fprintf(f, "%s\"%s\": ", k > 0 ? ", " : "", NAMES[k]);
        if (!r->requested) {
            fputs("\"not requested\"", f);
        } else if (r->granted) {
            fputs("\"granted\"", f);
        } else {
            fprintf(f, "\"refused: %s\"", strerror(r->err));
        }
    }
    fputc('}', f);
}
