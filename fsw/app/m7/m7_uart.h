/* SPDX-License-Identifier: Apache-2.0
 *
 * Polled driver of the CMSDK APB UART (Arm DDI0479, chapter 4; m7_board.h): 8N1, a one-byte
 * transmit and receive register each, no interrupts. The baud divider is set for form's sake:
 * QEMU's model moves bytes as fast as its character device takes them.
 */
#ifndef EDL_M7_UART_H
#define EDL_M7_UART_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct {
    uint32_t base;
    uint32_t overruns; /* bytes lost because the receive register was full (RXOVERRUN seen) */
} m7_uart_t;

void m7_uart_init(m7_uart_t *u, uint32_t base, uint32_t baud);

/* true and *byte if a byte has arrived; never waits. */
bool m7_uart_read(m7_uart_t *u, uint8_t *byte);

/* Waits while the transmit register is full, then sends. */
void m7_uart_write(const m7_uart_t *u, const uint8_t *bytes, size_t n);

#endif
