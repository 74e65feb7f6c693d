/* The board image on an STM32F405/407 (RM0090 §3.3: flash sectors 0–3 of 16 KB at 0x08000000, then
   64 KB and 128 KB sectors; 128 KB of SRAM at 0x20000000 that DMA reaches, 64 KB of CCM that it
   does not). Sector 0 holds the vector table, sector 1 is kept free for a configuration page (so
   that erasing it never touches code), the code starts at sector 2. The regions are held to the
   issue's budget, 512 KB of flash and 128 KB of RAM in all, which an STM32F411 also has. */
MEMORY
{
  VECTORS (rx)  : ORIGIN = 0x08000000, LENGTH = 16K
  CONFIG  (r)   : ORIGIN = 0x08004000, LENGTH = 16K
  FLASH   (rx)  : ORIGIN = 0x08008000, LENGTH = 512K - 32K
  RAM     (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}
STACK_SIZE = 16K;
__config_page_start = ORIGIN(CONFIG);
__config_page_size = LENGTH(CONFIG);
INCLUDE cortex_m4f_sections.ld
