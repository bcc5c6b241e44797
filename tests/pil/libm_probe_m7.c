/* SPDX-License-Identifier: Apache-2.0
 *
 * The libm probe on the Cortex-M7 (fsw/app/m7's start-up code and console, newlib's libm): the
 * lines go to the console (QEMU's second serial port), then the emulation ends (status 0).
 */
#include "libm_probe.h"
#include "m7_console.h"

int m7_main(void);

int m7_main(void)
{
    m7_console_init();
    libm_probe(m7_console_text);
    m7_console_text("end\n");
    return 0;
}
