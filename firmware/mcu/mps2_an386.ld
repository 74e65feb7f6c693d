/* QEMU's mps2-an386 (Arm MPS2 FPGA image AN386: Cortex-M4 with FPU): the code in ZBT SSRAM1 at
   0x00000000, data, heap and stack in SSRAM2/3 at 0x20000000. The simulated-unit image runs the
   simulation beside the firmware, so it has far more RAM than a board; cortex_m4f_sections.ld
   lays out the sections as on a board. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
REGION_ALIAS("VECTORS", FLASH);
STACK_SIZE = 32K;
INCLUDE cortex_m4f_sections.ld
