// A recording that does not follow the procedure is refused, naming the step that is wrong.
#include <gtest/gtest.h>

#include <string>

#include "driftless/calibrate/procedure_data.hpp"
#include "driftless/firmware/unit_config.hpp"
#include "procedure_simulator.hpp"

namespace driftless::cal {
namespace {

std::string rejection(const test::SimulatorOptions& o) {
  const fw::UnitConfig config;
  const test::SimulatedProcedure sim = test::simulate_procedure(o, config.estimator);
  ProcedureSettings s;
  s.latitude_deg = o.latitude_deg;
  try {
    extract_procedure({sim.recording}, config.estimator, s);
  } catch (const ProcedureError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CalibrateProcedure, MissingOrientationIsNamed) {
  test::SimulatorOptions o;
  o.steps = {{0}, {1}, {2}, {4}, {5}};
  EXPECT_EQ(rejection(o), "orientation '-x up' not found (found: +z, -z, +x, +y, -y)");
}

TEST(CalibrateProcedure, MissingSwingsAreNamed) {
  test::SimulatorOptions o;
  o.steps[0].swing_rate_dps = 0.0;
  EXPECT_EQ(rejection(o), "orientation '+z up': no constant-rate swings found (expected ±30 °/s about the vertical)");
}

TEST(CalibrateProcedure, WrongSwingRateIsNamed) {
  test::SimulatorOptions o;
  for (test::Step& s : o.steps) s.swing_rate_dps = 45.0;
  const std::string message = rejection(o);
  EXPECT_EQ(message.rfind("swing rate 4", 0), 0u) << message;
  EXPECT_NE(message.find(" °/s does not match --table-rate-dps 30"), std::string::npos) << message;
}

TEST(CalibrateProcedure, ShortRestIsNamed) {
  test::SimulatorOptions o;
  o.steps[1].rest_s = 14.0;
  const std::string message = rejection(o);
  EXPECT_EQ(message.rfind("rest in '-z up' too short: ", 0), 0u) << message;
  EXPECT_NE(message.find(" s settled, need ≥ 20 s"), std::string::npos) << message;
}

TEST(CalibrateProcedure, TheFullProcedureIsAccepted) {
  EXPECT_EQ(rejection(test::SimulatorOptions{}), "accepted");
}

}  // namespace
}  // namespace driftless::cal
