/* SPDX-License-Identifier: Apache-2.0
 *
 * Linker script of the Cortex-M7 PIL image (docs/embedded.md) for QEMU's mps2-an500 (the Arm
 * MPS2 board with the AN500 FPGA image: 4 MiB SSRAM at 0x00000000 for code, 4 MiB at 0x20000000
 * for data). The regions are the flight target's budgets, not the board's size: flash 512 KiB,
 * RAM EDL_RAM_BYTES (256 KiB unless the build says otherwise) including the stack of
 * EDL_STACK_BYTES at its top, so an image that would not fit the target fails to link
 * ("region `RAM' overflowed"). .data is copied from flash and .bss zeroed by startup.c.
 */
MEMORY
{
    FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 512K
    RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = EDL_RAM_BYTES
}

ENTRY(m7_reset)

SECTIONS
{
    .text : {
        KEEP(*(.vectors))
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(8);
    } > FLASH

    .ARM.exidx : {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > FLASH

    .stack (NOLOAD) : {
        . = ALIGN(8);
        . = . + EDL_STACK_BYTES;
        m7_stack_top = .;
    } > RAM

    .data : {
        . = ALIGN(8);
        m7_data_start = .;
        *(.data .data.*)
        . = ALIGN(8);
        m7_data_end = .;
    } > RAM AT > FLASH
    m7_data_load = LOADADDR(.data);

    .bss (NOLOAD) : {
        . = ALIGN(8);
        m7_bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(8);
        m7_bss_end = .;
    } > RAM

}
