// The calibration file loader on arbitrary text. Checked: a file comes back exactly when there is
// no issue; a loaded file's id is the id of its parameters; and writing it out again gives a text
// that loads to the same parameters and id and writes out identically (the file round-trips).
#include <cstddef>
#include <cstdint>
#include <string>

#include "driftless/estimator/calibration.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace driftless;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz/calibration.toml";
  const fw::CalibrationLoad load = fw::load_calibration_text(text, source);
  FUZZ_CHECK(load.file.has_value() == load.issues.empty(), "a calibration exactly when there is no issue");
  for (const auto& issue : load.issues) {
    FUZZ_CHECK(issue.file == source, "an issue names the source");
    FUZZ_CHECK(!issue.field.empty() && !issue.message.empty(), "an issue names a field and says what is wrong");
  }
  if (!load.file) return 0;
  const est::Calibration& calibration = load.file->calibration;
  FUZZ_CHECK(calibration.id == est::calibration_id(calibration), "a loaded file's id matches its parameters");

  const std::string written = fw::format_calibration_file(*load.file);
  const fw::CalibrationLoad again = fw::load_calibration_text(written, source);
  FUZZ_CHECK(again.file.has_value(), "what is written from a loaded file loads");
  FUZZ_CHECK(again.file->calibration.id == calibration.id, "with the same id");
  FUZZ_CHECK(est::calibration_id(again.file->calibration) == calibration.id, "and the same parameters");
  FUZZ_CHECK(fw::format_calibration_file(*again.file) == written, "and writes out to the same text");
  return 0;
}
