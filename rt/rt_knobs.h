/* SPDX-License-Identifier: Apache-2.0
 *
 * Real-time knobs for a host process (docs/real-time.md): mlockall(MCL_CURRENT | MCL_FUTURE)
 * with a prefaulted stack, SCHED_FIFO at a priority, CPU affinity to one core, and the timer
 * slack (prctl PR_SET_TIMERSLACK; SCHED_OTHER threads have 50 us by default). Each requested
 * knob is reported as granted or refused with the errno; refusal is fatal only when strict.
 */
#ifndef EDL_RT_KNOBS_H
#define EDL_RT_KNOBS_H

#include <stdbool.h>
#include <stdio.h>

typedef struct {
    bool mlock;
    int fifo_priority;   /* 1..99; 0: stay SCHED_OTHER */
    int cpu;             /* pin to this CPU; -1: no pinning */
    long timer_slack_ns; /* > 0: set it; 0: leave it */
} rt_knobs_request_t;

typedef enum {
    RT_KNOB_MLOCK = 0,
    RT_KNOB_FIFO,
    RT_KNOB_AFFINITY,
    RT_KNOB_SLACK,
    RT_KNOB_COUNT
} rt_knob_t;

typedef struct {
    bool requested, granted;
    int err; /* errno of the refusal */
} rt_knob_result_t;

typedef struct {
    rt_knob_result_t knob[RT_KNOB_COUNT];
} rt_knobs_report_t;

/* Applies what is requested. Returns 0, or -1 if a requested knob was refused. */
int rt_knobs_apply(const rt_knobs_request_t *req, rt_knobs_report_t *rep);
const char *rt_knob_name(rt_knob_t k);
/* One line per requested knob: "mlockall: granted" / "SCHED_FIFO 80: refused (EPERM ...)". */
void rt_knobs_print(const rt_knobs_request_t *req, const rt_knobs_report_t *rep, FILE *f);
/* A JSON object {"mlockall": "granted", "sched_fifo": "refused: Operation not permitted", ...}
 * with only the requested knobs ("not requested" for the others). */
void rt_knobs_json(const rt_knobs_report_t *rep, FILE *f);

#endif
