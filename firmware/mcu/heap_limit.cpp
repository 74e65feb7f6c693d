// newlib's heap for an image without semihosting: it grows from the end of .bss up to the
// stack's painted region (__heap_limit, cortex_m4f_sections.ld) and no further, so that a start-up
// allocation too large for the board fails as an allocation instead of overwriting the stack.
#include <cerrno>
#include <cstddef>
#include <cstdint>

extern "C" {
extern char end;
extern char __heap_limit;

void* _sbrk(std::ptrdiff_t increment) {
  static char* heap_end = &end;
  char* const previous = heap_end;
  if (increment > &__heap_limit - heap_end || increment < &end - heap_end) {
    errno = ENOMEM;
    return reinterpret_cast<void*>(-1);
  }
  heap_end += increment;
  return previous;
}
}
