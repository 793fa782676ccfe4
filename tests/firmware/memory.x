/* Arm MPS2+ FPGA image AN386 (Cortex-M4), as qemu-system-arm's `mps2-an386` models it:
 * 4 MiB ZBT SSRAM1 at 0x0 holds the code (the board loads it there; there is no flash),
 * 4 MiB ZBT SSRAM2/3 at 0x20000000 is the data RAM. Source: Arm "Application Note AN386"
 * memory map, and qemu hw/arm/mps2.c. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
