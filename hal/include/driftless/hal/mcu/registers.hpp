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

// A bus master's registers (a DMA controller): also the address under which it sees a buffer in
// memory. On the chip that is the buffer's own address; a host model hands out addresses of its
// own and finds the buffer again by them.
class BusMasterRegisters : public Registers {
 public:
  virtual std::uint32_t bus_address(const void* memory) = 0;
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

class MemoryMappedBusMaster final : public BusMasterRegisters {
 public:
  explicit MemoryMappedBusMaster(std::uintptr_t base) : registers_(base) {}
  std::uint32_t read(std::uint32_t offset) override { return registers_.read(offset); }
  void write(std::uint32_t offset, std::uint32_t value) override { registers_.write(offset, value); }
  std::uint32_t bus_address(const void* memory) override {
    return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(memory));
  }

 private:
  MemoryMappedRegisters registers_;
};

}  // namespace driftless::hal::mcu
