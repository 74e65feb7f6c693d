#pragma once
// A peripheral's 32-bit registers, by byte offset from its base. On the microcontroller they are
// volatile loads and stores at the base address; on a host a register-level model of the
// peripheral stands behind the same interface, so each backend is tested as it runs.
#include <cstdint>

namespace driftless::hal::mcu {

class Registers {
 public:
  virtual ~Registers() = default;
  virtual std::uint32_t read(std::uint32_t offset) = 0;
  virtual void write(std::uint32_t offset, std::uint32_t value) = 0;
};

class MemoryMappedRegisters final : public Registers {
 public:
  explicit MemoryMappedRegisters(std::uintptr_t base) : base_(base) {}
  std::uint32_t read(std::uint32_t offset) override { return *reinterpret_cast<volatile std::uint32_t*>(base_ + offset); }
  void write(std::uint32_t offset, std::uint32_t value) override {
    *reinterpret_cast<volatile std::uint32_t*>(base_ + offset) = value;
  }

 private:
  std::uintptr_t base_;
};

}  // namespace driftless::hal::mcu
