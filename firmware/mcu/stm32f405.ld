/* STM32F405/407 (RM0090): 1 MB flash at 0x08000000, 128 KB SRAM1+SRAM2 at 0x20000000 (the 64 KB
   CCM RAM is left out: DMA cannot reach it). The image keeps to the budget of docs/mcu.md, 512 KB of
   flash (sectors 0 to 7) and 128 KB of RAM; the unit's configuration page is flash sector 11
   (0x080E0000), which an image update never erases. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 512K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}
STACK_SIZE = 8K;
INCLUDE cortex_m4f_sections.ld
