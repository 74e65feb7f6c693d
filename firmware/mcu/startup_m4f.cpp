// Reset and fault entry of a Cortex-M4F image: the vector table, the copy of .data from flash, the
// zeroing of .bss, the FPU switched on before any floating-point instruction, the stack painted for
// its high-water mark, static constructors, main. Each image says what a fault does (mcu_stop).
#include <cstdint>
#include <cstdlib>

#include "mcu_runtime.hpp"

extern "C" {
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _sstack, _estack;
void __libc_init_array();
// The image's main under another name: ISO C++ forbids calling main itself.
int application_main() asm("main");
[[noreturn]] void Reset_Handler();
[[noreturn]] void fault_handler();
}

namespace {

constexpr std::uint32_t kStackPaint = 0xC0FFEE00u;

using Handler = void (*)();

// ARMv7-M: initial stack pointer, then reset and the system exceptions (the images poll their
// peripherals; interrupts they enable add their vectors behind these).
struct VectorTable {
  std::uint32_t* initial_stack;
  Handler handlers[15];
};

[[gnu::section(".isr_vector"), gnu::used]] const VectorTable vectors{
    &_estack,
    {Reset_Handler, fault_handler /* NMI */, fault_handler /* HardFault */, fault_handler /* MemManage */,
     fault_handler /* BusFault */, fault_handler /* UsageFault */, nullptr, nullptr, nullptr, nullptr,
     fault_handler /* SVCall */, fault_handler /* DebugMonitor */, nullptr, fault_handler /* PendSV */,
     fault_handler /* SysTick */}};

}  // namespace

extern "C" void Reset_Handler() {
  // CPACR: full access to coprocessors 10 and 11, the FPU.
  auto* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  *cpacr = *cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
  for (std::uint32_t *from = &_sidata, *to = &_sdata; to < &_edata;) *to++ = *from++;
  for (std::uint32_t* p = &_sbss; p < &_ebss;) *p++ = 0;
  // Volatile: to the compiler the stack below this frame holds nothing, and the stores would go.
  volatile std::uint32_t* const sp = static_cast<std::uint32_t*>(__builtin_frame_address(0)) - 16;
  for (volatile std::uint32_t* p = &_sstack; p < sp;) *p++ = kStackPaint;
  __libc_init_array();
  std::exit(application_main());
}

// The C runtime's start files are left out (-nostartfiles: this file is the start-up); what they
// would define and newlib still asks for: the empty _init/_fini hooks (.init_array serves instead)
// and the handle atexit registrations name this image by.
extern "C" {
void _init() {}
void _fini() {}
void* __dso_handle = &__dso_handle;
}

extern "C" void fault_handler() { driftless::mcu::mcu_stop("processor fault"); }

namespace driftless::mcu {

std::size_t stack_high_water_bytes() {
  const volatile std::uint32_t* p = &_sstack;
  while (p < &_estack && *p == kStackPaint) ++p;
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(&_estack) - reinterpret_cast<std::uintptr_t>(p));
}

std::size_t stack_size_bytes() {
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(&_estack) - reinterpret_cast<std::uintptr_t>(&_sstack));
}

}  // namespace driftless::mcu
