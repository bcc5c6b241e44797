/* SPDX-License-Identifier: Apache-2.0
 *
 * Semihosting exit (see m7_semihost.h): on M-profile the call is BKPT 0xAB with the operation in
 * r0 and the address of its parameter block in r1.
 */
#include "m7_semihost.h"

#include <stdint.h>

#define SYS_EXIT_EXTENDED            0x20u
#define ADP_STOPPED_APPLICATION_EXIT 0x20026u

void m7_semihost_exit(int code)
{
    uint32_t block[2] = {ADP_STOPPED_APPLICATION_EXIT, (uint32_t)code};
    register uint32_t r0 __asm__("r0") = SYS_EXIT_EXTENDED;
    register uint32_t *r1 __asm__("r1") = block;
    for (;;) { /* the debugger ends the run; without one, stay here */
        __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    }
}
