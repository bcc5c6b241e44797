/* SPDX-License-Identifier: Apache-2.0
 *
 * Start-up code of the Cortex-M7 PIL image (Armv7-M architecture reference manual, B1.5: the
 * vector table, reset and exception entry): the vector table (initial stack pointer, reset,
 * faults), the reset handler that turns on the FPU (CPACR, CP10 and CP11), copies .data from
 * flash, zeroes .bss and calls m7_main, and a fault handler that reports the fault on the
 * console and ends the emulation with status 3 (m7_semihost.h). The handler first moves the
 * stack pointer back to the top of the stack: a fault from a stack overflow (a bus fault below
 * RAM, m7.ld) leaves none to report with. Symbols from m7.ld.
 */
#include <stdint.h>
#include <string.h>

#include "m7_board.h"
#include "m7_console.h"
#include "m7_semihost.h"

extern uint32_t m7_data_start, m7_data_end, m7_data_load, m7_bss_start, m7_bss_end, m7_stack_top;

int m7_main(void);
void m7_reset(void);
void m7_fault(void);

#define M7_VECTORS 16u /* the Armv7-M system exceptions; the image enables no interrupt */

typedef void (*m7_vector_t)(void);

__attribute__((section(".vectors"), used)) static const m7_vector_t VECTORS[M7_VECTORS] = {
    (m7_vector_t)(uintptr_t)&m7_stack_top, /* initial main stack pointer */
    m7_reset,
    m7_fault, /* NMI */
    m7_fault, /* HardFault */
    m7_fault, /* MemManage */
    m7_fault, /* BusFault */
    m7_fault, /* UsageFault */
    0,
    0,
    0,
    0,
    m7_fault, /* SVCall */
    m7_fault, /* DebugMonitor */
    0,
    m7_fault, /* PendSV */
    m7_fault, /* SysTick */
};

void m7_fault_report(void);

void m7_fault_report(void)
{
    m7_console_line("edl-fsw-m7: processor fault (a stack overflow, or a bad access); stopping");
    m7_semihost_exit(3);
}

__attribute__((naked)) void m7_fault(void)
{
    __asm__ volatile("ldr r0, =m7_stack_top\n\t"
                     "mov sp, r0\n\t"
                     "b m7_fault_report\n\t"
                     ".ltorg");
}

void m7_reset(void)
{
    *m7_reg(M7_SCB_CPACR, 0u) |= 0xFu << 20; /* CP10, CP11: full access */
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    size_t data = (size_t)((uintptr_t)&m7_data_end - (uintptr_t)&m7_data_start);
    memcpy(&m7_data_start, &m7_data_load, data);
    memset(&m7_bss_start, 0, (size_t)((uintptr_t)&m7_bss_end - (uintptr_t)&m7_bss_start));
    m7_semihost_exit(m7_main());
}
