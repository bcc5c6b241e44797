/* SPDX-License-Identifier: Apache-2.0
 *
 * Console on UART1 (see m7_console.h).
 */
#include "m7_console.h"

#include <string.h>

#include "m7_board.h"
#include "m7_uart.h"

#define CONSOLE_BAUD 115200u

static m7_uart_t console_uart(void)
{
    m7_uart_t u = {M7_UART1_BASE, 0u};
    return u;
}

void m7_console_init(void)
{
    m7_uart_t u;
    m7_uart_init(&u, M7_UART1_BASE, CONSOLE_BAUD);
}

void m7_console_text(const char *text)
{
    m7_uart_t u = console_uart();
    m7_uart_write(&u, (const uint8_t *)text, strlen(text));
}

void m7_console_u64(uint64_t value)
{
    char digits[21];
    size_t n = sizeof digits;
    digits[--n] = '\0';
    do {
        digits[--n] = (char)('0' + value % 10u);
        value /= 10u;
    } while (value != 0u && n > 0u);
    m7_console_text(&digits[n]);
}

void m7_console_line(const char *text)
{
    m7_console_text(text);
    m7_console_text("\n");
}
