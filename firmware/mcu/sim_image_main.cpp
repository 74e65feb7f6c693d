// driftless-m4f-sim.elf: the unit's firmware on the Cortex-M4F with the simulated unit linked in
// where a board has its chips: the same superloop, drivers and float estimator as the board image,
// on the simulated I2C bus, data-ready lines and virtual clock (firmware/sim_board, as the driftless
// program composes them). The MAVLink stream goes out of the CMSDK UART of QEMU's mps2-an386; the
// run ends by itself after its unit time, through semihosting, with a summary on QEMU's stdout.
//   qemu-system-arm -M mps2-an386 -nographic -semihosting -serial file:stream.bin -kernel driftless-m4f-sim.elf
// The scenario, sensor grade, seed and length are compiled in (firmware/mcu/CMakeLists.txt); the
// unit configuration is the built-in one, uncalibrated, as `driftless --uncalibrated` runs it.
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include "driftless/firmware/stream_publisher.hpp"
#include "driftless/firmware/superloop.hpp"
#include "driftless/hal/mcu/cmsdk_uart.hpp"
#include "driftless/sim_board/sim_board.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "instruction_meter.hpp"
#include "mcu_runtime.hpp"
#include "semihosting.hpp"

extern "C" void initialise_monitor_handles();

namespace {

using namespace driftless;

constexpr std::uintptr_t kUart0Base = 0x40004000u;  // mps2-an386: APB UART0, QEMU's first -serial
constexpr std::uint32_t kApbClockHz = 25'000'000;

// In static storage, as on a board: the loop alone is 75 KB (its transmit queue 32 KB), which no
// stack should hold.
std::optional<simboard::SimBoard> g_board;
std::optional<fw::Superloop> g_loop;

[[noreturn]] void finish(int status) {
  std::fflush(stdout);
  mcu::semihosting_exit(status);
}

int run() {
  fw::UnitConfig config;
  config.calibration.allow_uncalibrated = true;
  const std::vector<est::ConfigError> errors = est::validate(config.estimator);
  for (const est::ConfigError& e : errors) std::printf("driftless-m4f-sim: configuration %s: %s\n", e.field.c_str(), e.message.c_str());
  if (!errors.empty()) return 1;
  if (!fw::link_fits(config.estimator.sample_rate_hz, fw::stream_rates_from(config), config.link.status_rate_hz, config.link.baud)) {
    std::printf("driftless-m4f-sim: the stream does not fit %d baud\n", config.link.baud);
    return 1;
  }
  const std::optional<sim::UnitPreset> preset = sim::preset_by_name(DRIFTLESS_MCU_SIM_PRESET);
  const std::optional<sim::Scenario> scenario = preset ? sim::make_scenario(DRIFTLESS_MCU_SIM_SCENARIO, *preset) : std::nullopt;
  if (!scenario) {
    std::printf("driftless-m4f-sim: no scenario %s with preset %s\n", DRIFTLESS_MCU_SIM_SCENARIO, DRIFTLESS_MCU_SIM_PRESET);
    return 1;
  }

  // Ground truth reaches tests and the bench on a host; this image keeps none (the host ring's
  // 65 536 samples would not fit its RAM).
  sim::SimUnitConfig unit = scenario->unit;
  unit.truth_capacity = 1;
  simboard::SimBoard& board = g_board.emplace(unit, config, DRIFTLESS_MCU_SIM_SEED);
  static hal::mcu::MemoryMappedRegisters uart_registers(kUart0Base);
  static hal::mcu::CmsdkUart uart(uart_registers, kApbClockHz, static_cast<std::uint32_t>(config.link.baud));
  // The simulated chips, lines and clock behind meters that keep their time out of the firmware's.
  static mcu::TickCounter ticks;
  const double instructions_per_tick = ticks.instructions_per_tick();
  static mcu::SimulationTime simulation{&ticks, 0};
  fw::Board simulated = board.board(&uart);
  static mcu::MeteredI2cBus bus(*simulated.i2c, simulation);
  static mcu::MeteredClock clock(*simulated.clock, simulation);
  static mcu::MeteredEdgeInput line1(*simulated.data_ready[0], simulation);
  static mcu::MeteredEdgeInput line2(*simulated.data_ready[1], simulation);
  simulated.i2c = &bus;
  simulated.clock = &clock;
  simulated.data_ready = {&line1, &line2};
  // What the firmware itself takes from the heap (the board image's share: there the backends are
  // static and nothing else allocates), apart from the simulation's.
  const std::uint32_t allocations_before_loop = mcu::heap_allocations();
  const auto in_use_before_loop = static_cast<long>(mallinfo().uordblks);
  fw::Superloop& loop = g_loop.emplace(simulated, config);
  static mcu::EstimatorStepMeter step_meter(config.estimator, ticks);
  loop.set_observer(&step_meter);
  std::string error;
  if (!loop.start(error)) {
    std::printf("driftless-m4f-sim: %s\n", error.c_str());
    return 1;
  }
  const std::uint32_t allocations_at_start = mcu::heap_allocations();
  const long loop_heap_bytes = static_cast<long>(mallinfo().uordblks) - in_use_before_loop;
  const double duration_s = DRIFTLESS_MCU_SIM_SECONDS;
  const std::uint64_t loop_start = ticks.now();
  const std::uint64_t simulation_start = simulation.inside;
  board.run_until(loop, hal::deadline_after(loop.boot_time(), duration_s));
  const std::uint64_t loop_ticks = ticks.now() - loop_start;
  const std::uint32_t allocations_in_loop = mcu::heap_allocations() - allocations_at_start;
  const std::uint64_t firmware_ticks =
      loop_ticks - (simulation.inside - simulation_start) - step_meter.ticks() - step_meter.calibrated_ticks();
  const bool drained = loop.drain_link();

  std::printf("driftless-m4f-sim: %s scenario, %s sensors, seed %d, %.1f s of unit time, uncalibrated\n",
              DRIFTLESS_MCU_SIM_SCENARIO, DRIFTLESS_MCU_SIM_PRESET, DRIFTLESS_MCU_SIM_SEED, duration_s);
  std::printf("  samples %llu   frames %llu   dropped %llu   link %s\n", static_cast<unsigned long long>(loop.counters().pairs),
              static_cast<unsigned long long>(loop.publisher().frames_encoded()),
              static_cast<unsigned long long>(loop.tx().frames_dropped() + loop.pairer().unpaired_drops()),
              drained ? "drained" : "left bytes queued");
  std::printf("  heap allocations: %lu while starting, %lu in the loop\n", static_cast<unsigned long>(allocations_at_start),
              static_cast<unsigned long>(allocations_in_loop));
  std::printf("  of those, the superloop's construction and start: %lu allocations, %ld bytes in use\n",
              static_cast<unsigned long>(allocations_at_start - allocations_before_loop), loop_heap_bytes);
  const double samples = static_cast<double>(std::max<std::uint64_t>(step_meter.steps(), 1));
  if (instructions_per_tick > 0.0) {
    std::printf("  instructions per dual sample (valid under qemu -icount shift=0; %.2f per SysTick tick): "
                "estimator step %.0f, whole loop without the simulation %.0f\n",
                instructions_per_tick, static_cast<double>(step_meter.ticks()) * instructions_per_tick / samples,
                static_cast<double>(firmware_ticks) * instructions_per_tick / samples);
    std::printf("  estimator step as a calibrated unit runs it (the nominal end points as its calibration: landing "
                "states, step detectors on) %.0f\n",
                static_cast<double>(step_meter.calibrated_ticks()) * instructions_per_tick / samples);
  } else {
    std::printf("  instructions per dual sample: not measured (SysTick did not count; run QEMU with -icount shift=0)\n");
  }
  std::printf("  the loop's estimator and its timed copy %s on all %llu samples\n", step_meter.agreed() ? "agreed" : "DISAGREED",
              static_cast<unsigned long long>(step_meter.steps()));
  std::printf("  heap: %lu bytes taken from the system\n", static_cast<unsigned long>(mallinfo().arena));
  std::printf("  stack: %lu of %lu bytes used\n", static_cast<unsigned long>(mcu::stack_high_water_bytes()),
              static_cast<unsigned long>(mcu::stack_size_bytes()));
  return drained && step_meter.agreed() ? 0 : 1;
}

}  // namespace

namespace driftless::mcu {

void mcu_stop(const char* why) {
  std::printf("driftless-m4f-sim: stopped: %s\n", why);
  finish(3);
}

}  // namespace driftless::mcu

int main() {
  initialise_monitor_handles();
  // The simulation refuses a configuration it cannot model by throwing (the firmware does not
  // throw): this image, and only it, is built with exceptions to say so.
  try {
    finish(run());
  } catch (const std::exception& e) {
    std::printf("driftless-m4f-sim: the simulated unit refused its configuration: %s\n", e.what());
    finish(2);
  }
}
