/* SPDX-License-Identifier: Apache-2.0
 *
 * The PIL image's console on UART1 (QEMU's second serial port): lines of text with unsigned
 * decimal numbers, written without printf (the image links no stdio).
 */
#ifndef EDL_M7_CONSOLE_H
#define EDL_M7_CONSOLE_H

#include <stdint.h>

void m7_console_init(void);
void m7_console_text(const char *text);
void m7_console_u64(uint64_t value);
/* text and a newline */
void m7_console_line(const char *text);

#endif
