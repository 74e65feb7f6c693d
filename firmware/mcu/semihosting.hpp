#pragma once
// Arm semihosting (IHI 0056), which QEMU's -semihosting serves: the simulated-unit image's way to
// end the emulation with an exit status. Only under a debugger or an emulator: on a board without
// one the breakpoint instruction faults.
namespace driftless::mcu {

[[noreturn]] void semihosting_exit(int status);

}  // namespace driftless::mcu
