// Counts every heap allocation of the image: newlib's reentrant allocators, which malloc, calloc,
// realloc, operator new and newlib's own stdio all end in, are wrapped by the linker
// (-Wl,--wrap=_malloc_r,...). The firmware allocates only while it starts; the images report the
// count after start-up so that a change that allocates in the loop is seen.
#include <cstddef>
#include <cstdint>

#include "mcu_runtime.hpp"

struct _reent;

namespace {
std::uint32_t g_allocations = 0;
}

extern "C" {
void* __real__malloc_r(_reent* r, std::size_t size);
void* __real__calloc_r(_reent* r, std::size_t count, std::size_t size);
void* __real__realloc_r(_reent* r, void* p, std::size_t size);

void* __wrap__malloc_r(_reent* r, std::size_t size) {
  ++g_allocations;
  return __real__malloc_r(r, size);
}
void* __wrap__calloc_r(_reent* r, std::size_t count, std::size_t size) {
  ++g_allocations;
  return __real__calloc_r(r, count, size);
}
void* __wrap__realloc_r(_reent* r, void* p, std::size_t size) {
  ++g_allocations;
  return __real__realloc_r(r, p, size);
}
}

namespace driftless::mcu {
std::uint32_t heap_allocations() { return g_allocations; }
}  // namespace driftless::mcu
