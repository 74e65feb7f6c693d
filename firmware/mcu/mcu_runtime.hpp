#pragma once
// What the start-up code and the allocation counter of a Cortex-M4F image tell its main.
#include <cstddef>
#include <cstdint>

namespace driftless::mcu {

// Stops the image after a fault it cannot go on from; each image defines what that means (the
// simulated-unit image reports and exits QEMU with a failure, a board resets).
[[noreturn]] void mcu_stop(const char* why);

// Bytes of stack ever used (the painted stack's high-water mark) and the stack's size.
std::size_t stack_high_water_bytes();
std::size_t stack_size_bytes();

// Heap allocations since reset (every malloc, calloc and realloc of newlib, operator new's
// among them), counted by allocation_count.cpp through the linker's --wrap.
std::uint32_t heap_allocations();

}  // namespace driftless::mcu
