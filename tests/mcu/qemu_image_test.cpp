// The Cortex-M4F simulated-unit image (build-mcu/bin/driftless-m4f-sim.elf) under QEMU's
// mps2-an386 streams the very frames this host build's driftless program records for the same
// scenario, sensors and seed: this build computes the estimator in float as the image does
// (DRIFTLESS_ESTIMATOR_FLOAT), with the same IEEE operations in the same order (no contraction
// into fused multiply-adds on either side, Eigen without SIMD as on the M4F), so the frames are
// equal byte for byte, not only to float precision. driftless-recv then reads the raw capture as it
// reads the host's tlog.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "driftless/mavlink/parser.hpp"
#include "driftless/recording/tlog.hpp"

namespace driftless::test {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) {
  std::string text(1, '\'');  // appended, not `"'" + ...`: GCC 12 warns falsely (-Wrestrict) on that
  text += p.string();
  text += '\'';
  return text;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Frames {
  std::vector<std::vector<std::uint8_t>> bytes;
  std::vector<std::uint32_t> ids;
};

Frames frames_of_capture(const std::string& capture) {
  Frames f;
  mav::Parser parser;
  std::size_t fed = 0;
  for (const char c : capture) {
    ++fed;
    parser.feed(static_cast<std::uint8_t>(c), [&](const mav::Frame& frame) {
      const std::size_t length = mav::frame_length_v2(frame.payload_length, frame.is_signed());
      f.bytes.emplace_back(capture.begin() + static_cast<std::ptrdiff_t>(fed - length), capture.begin() + static_cast<std::ptrdiff_t>(fed));
      f.ids.push_back(frame.message_id);
    });
  }
  return f;
}

Frames frames_of_tlog(const fs::path& path) {
  Frames f;
  std::ifstream in(path, std::ios::binary);
  mav::TlogReader reader(in);
  mav::TlogRecord record;
  while (reader.next(record) == mav::TlogReader::Status::record) {
    f.bytes.push_back(record.frame_bytes);
    f.ids.push_back(record.frame ? record.frame->message_id : 0xFFFFFFFFu);
  }
  return f;
}

class McuQemuImage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    work_ = fs::path(DRIFTLESS_MCU_TEST_WORK_DIR);
    fs::remove_all(work_);
    fs::create_directories(work_);
    const fs::path capture = work_ / "m4f-stream.bin";
    const fs::path summary = work_ / "m4f-summary.txt";
    qemu_status_ = run("timeout 1200 " + quoted(DRIFTLESS_QEMU_SYSTEM_ARM) +
                       " -M mps2-an386 -nographic -monitor none -semihosting -serial file:" + capture.string() + " -kernel " +
                       quoted(DRIFTLESS_MCU_SIM_IMAGE) + " < /dev/null > " + quoted(summary));
    summary_ = read_file(summary);
    capture_ = read_file(capture);
    // The host program, with the scenario, sensors, seed and length the image says it ran.
    const std::regex run_line(R"(driftless-m4f-sim: (\w+) scenario, (\w+) sensors, seed (\d+), ([0-9.]+) s of unit time, uncalibrated)");
    std::smatch m;
    if (!std::regex_search(summary_, m, run_line)) return;
    host_status_ = run(quoted(DRIFTLESS_EXE) + " --scenario " + m[1].str() + " --preset " + m[2].str() + " --seed " + m[3].str() +
                       " --duration " + m[4].str() + " --uncalibrated --quiet --record " + quoted(work_ / "host.tlog") + " > /dev/null");
  }

  static inline fs::path work_;
  static inline int qemu_status_ = -1;
  static inline int host_status_ = -1;
  static inline std::string summary_;
  static inline std::string capture_;
};

TEST_F(McuQemuImage, RunsItsUnitTimeAndEndsByItself) {
  ASSERT_EQ(qemu_status_, 0) << summary_;
  EXPECT_NE(summary_.find("link drained"), std::string::npos) << summary_;
  EXPECT_NE(summary_.find(", 0 in the loop"), std::string::npos) << "no heap allocation after start-up:\n" << summary_;
  EXPECT_NE(summary_.find("its timed copy agreed"), std::string::npos) << summary_;
  EXPECT_GT(capture_.size(), 100'000u);
}

TEST_F(McuQemuImage, StreamsTheHostBuildsFramesByteForByte) {
  ASSERT_EQ(qemu_status_, 0) << summary_;
  ASSERT_EQ(host_status_, 0) << "the host program did not record the run the image reports:\n" << summary_;
  const fs::path host_tlog = work_ / "host.tlog";
  const Frames host = frames_of_tlog(host_tlog);
  const Frames image = frames_of_capture(capture_);
  ASSERT_GT(host.bytes.size(), 10'000u);
  std::size_t joined = 0;
  for (const auto& frame : image.bytes) joined += frame.size();
  EXPECT_EQ(joined, capture_.size()) << "every byte of the capture belongs to a frame";
  ASSERT_EQ(image.bytes.size(), host.bytes.size()) << "the image streamed a different number of frames";
  for (std::size_t i = 0; i < host.bytes.size(); ++i) {
    ASSERT_EQ(image.ids[i], host.ids[i]) << "frame " << i;
    ASSERT_EQ(image.bytes[i], host.bytes[i]) << "frame " << i << " (message " << host.ids[i] << ") differs";
  }
}

TEST_F(McuQemuImage, DriftlessRecvReadsTheRawCaptureAsItReadsTheTlog) {
  ASSERT_EQ(qemu_status_, 0) << summary_;
  ASSERT_EQ(host_status_, 0) << summary_;
  const fs::path host_tlog = work_ / "host.tlog";
  const fs::path from_capture = work_ / "recv-capture";
  const fs::path from_tlog = work_ / "recv-tlog";
  ASSERT_EQ(run(quoted(DRIFTLESS_RECV_EXE) + " " + quoted(work_ / "m4f-stream.bin") + " --out " + quoted(from_capture) + " > /dev/null"), 0);
  ASSERT_EQ(run(quoted(DRIFTLESS_RECV_EXE) + " " + quoted(host_tlog) + " --out " + quoted(from_tlog) + " > /dev/null"), 0);
  for (const char* table : {"corrected.csv", "bias.csv", "raw.csv", "status.csv"}) {
    std::istringstream a(read_file(from_capture / table));
    std::istringstream b(read_file(from_tlog / table));
    std::string line_a;
    std::string line_b;
    std::size_t lines = 0;
    bool more_a = static_cast<bool>(std::getline(a, line_a));
    bool more_b = static_cast<bool>(std::getline(b, line_b));
    for (; more_a && more_b; more_a = static_cast<bool>(std::getline(a, line_a)), more_b = static_cast<bool>(std::getline(b, line_b))) {
      ++lines;
      ASSERT_EQ(line_a, line_b) << table << " line " << lines;
    }
    EXPECT_EQ(more_a, more_b) << table << ": one file is longer, after " << lines << " lines";
    EXPECT_GT(lines, 50u) << table;
  }
}

}  // namespace
}  // namespace driftless::test
