// driftless-calibration-page: a calibration file (driftless-calibrate's TOML) as the page a board
// keeps in flash (firmware/include/driftless/firmware/calibration_page.hpp), checked by reading it
// back as the board will, with the command that writes it to the board.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "driftless/cli/cli.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/firmware/calibration_page.hpp"

namespace {

using namespace driftless;

constexpr const char* kProgram = "driftless-calibration-page";
constexpr unsigned kPageAddress = 0x08004000u;  // the board image's sector 1 (firmware/mcu/stm32f4_board.ld)

struct Settings {
  std::string input;
  std::string out = "calibration-page.bin";
};

void describe_command_line(CLI::App& app, Settings& s) {
  app.add_option("CALIBRATION", s.input, "a calibration file written by driftless-calibrate")->required()->check(CLI::ExistingFile);
  app.add_option("--out", s.out, "the page's bytes, to be written at 0x08004000 of the board's flash")->capture_default_str();
  app.footer("Example:\n"
             "  driftless-calibration-page cal.toml --out page.bin\n"
             "then write page.bin to the board's flash at 0x08004000 (st-flash write page.bin 0x08004000). The board\n"
             "reads the page at start; DRIFTLESS_STATUS.calibration_page (driftless-recv's summary) says whether it was\n"
             "loaded or why it was refused.");
}

int write_page(const Settings& s) {
  const fw::CalibrationLoad load = fw::load_calibration_file(s.input);
  if (!load.file) {
    for (const fw::ConfigIssue& issue : load.issues) cli::report(kProgram, fw::format_issue(issue));
    throw cli::Stop{cli::kBadInput, s.input + ": not a usable calibration file; no page written"};
  }
  std::vector<std::uint8_t> page(fw::kCalibrationPageBytes);
  const std::size_t size = fw::encode_calibration_page(load.file->calibration, page);
  const fw::CalibrationPageRead check = fw::read_calibration_page(std::span<const std::uint8_t>(page.data(), size));
  if (check.state != fw::CalibrationPageState::loaded || check.calibration.id != load.file->calibration.id)
    throw cli::Stop{cli::kBadInput, std::string("the page does not read back: ") + fw::to_string(check.state)};
  std::ofstream out(s.out, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(page.data()), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw cli::Stop{cli::kBadOutput, s.out + ": cannot write the page"};
  std::printf("%s: calibration %s, %zu bytes in %s\n", kProgram, fw::format_calibration_id(load.file->calibration.id).c_str(), size,
              s.out.c_str());
  std::printf("write it to the board at 0x%08X, e.g.  st-flash write %s 0x%08X\n", kPageAddress, s.out.c_str(), kPageAddress);
  return cli::kSuccess;
}

}  // namespace

constexpr const char* kDescription = "Turn a calibration file into the calibration page a board keeps in flash.";

int main(int argc, char** argv) {
  return cli::run_main<Settings>(kProgram, kDescription, argc, argv, describe_command_line, write_page);
}
