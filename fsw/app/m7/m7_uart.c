/* SPDX-License-Identifier: Apache-2.0
 *
 * CMSDK APB UART, polled (see m7_uart.h).
 */
#include "m7_uart.h"

#include "m7_board.h"

void m7_uart_init(m7_uart_t *u, uint32_t base, uint32_t baud)
{
    u->base = base;
    u->overruns = 0u;
    *m7_reg(base, M7_UART_BAUDDIV) = M7_PCLK_HZ / baud;
    *m7_reg(base, M7_UART_CTRL) = M7_UART_CTRL_TX_EN | M7_UART_CTRL_RX_EN;
}

bool m7_uart_read(m7_uart_t *u, uint8_t *byte)
{
    uint32_t state = *m7_reg(u->base, M7_UART_STATE);
    if ((state & M7_UART_STATE_RXOVR) != 0u) {
        u->overruns++;
        *m7_reg(u->base, M7_UART_STATE) = M7_UART_STATE_RXOVR; /* write 1 to clear */
    }
    if ((state & M7_UART_STATE_RXFULL) == 0u) {
        return false;
    }
    *byte = (uint8_t)*m7_reg(u->base, M7_UART_DATA);
    return true;
}

void m7_uart_write(const m7_uart_t *u, const uint8_t *bytes, size_t n)
{
    for (size_t i = 0u; i < n; i++) {
        while ((*m7_reg(u->base, M7_UART_STATE) & M7_UART_STATE_TXFULL) != 0u) {
        }
        *m7_reg(u->base, M7_UART_DATA) = bytes[i];
    }
}
