/* SPDX-License-Identifier: Apache-2.0
 *
 * Driver of CMSDK APB timer 0 (Arm DDI0479, chapter 4; m7_board.h) as a free-running clock: the
 * 32-bit down-counter reloads from 0xFFFFFFFF at the 25 MHz peripheral clock (a wrap every
 * 171.8 s), extended to 64 bits in software; it must be read at least once per wrap, which the
 * main loop's polling does. Used for the start-up and frame time-outs.
 */
#ifndef EDL_M7_TIMER_H
#define EDL_M7_TIMER_H

#include <stdint.h>

typedef struct {
    uint32_t last;  /* the counter at the previous read */
    uint64_t ticks; /* ticks since m7_timer_init */
} m7_timer_t;

void m7_timer_init(m7_timer_t *t);

/* Nanoseconds since m7_timer_init. */
int64_t m7_timer_now_ns(m7_timer_t *t);

#endif
