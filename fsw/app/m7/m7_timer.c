/* SPDX-License-Identifier: Apache-2.0
 *
 * CMSDK APB timer 0 as a clock (see m7_timer.h).
 */
#include "m7_timer.h"

#include "m7_board.h"

#define RELOAD 0xFFFFFFFFu

void m7_timer_init(m7_timer_t *t)
{
    *m7_reg(M7_TIMER0_BASE, M7_TIMER_CTRL) = 0u;
    *m7_reg(M7_TIMER0_BASE, M7_TIMER_RELOAD) = RELOAD;
    *m7_reg(M7_TIMER0_BASE, M7_TIMER_VALUE) = RELOAD;
    *m7_reg(M7_TIMER0_BASE, M7_TIMER_CTRL) = M7_TIMER_CTRL_EN;
    t->last = RELOAD;
    t->ticks = 0u;
}

int64_t m7_timer_now_ns(m7_timer_t *t)
{
    uint32_t v = *m7_reg(M7_TIMER0_BASE, M7_TIMER_VALUE);
    t->ticks += (uint32_t)(t->last - v); /* a down-counter: elapsed = previous - now, mod 2^32 */
    t->last = v;
    return (int64_t)(t->ticks * (1000000000u / M7_PCLK_HZ)); /* 40 ns a tick */
}
