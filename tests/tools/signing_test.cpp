// MAVLink signing end to end: a unit with a key obeys driftless-recv's signed commands and no one
// else's, and recv with the key keeps a damaged frame whose CRC-16 matches out of corrected.csv
// (docs/reliability.md, "Who may command the unit" and "Link errors").
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <regex>
#include <string>

#include "driftless/mavlink/crc.hpp"
#include "driftless/mavlink/signing.hpp"
#include "driftless/runfiles/run_readers.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

void write_key(const fs::path& path, const std::string& hex) { std::ofstream(path) << "# test key\n" << hex << "\n"; }

const std::string kUnitKey = "8c1f44a09e7d21b3c6f0085e9a2d7c4411aa0ff3b2c6d8e9017f3a5c9e2b4d61";
const std::string kOtherKey = "8c1f44a09e7d21b3c6f0085e9a2d7c4411aa0ff3b2c6d8e9017f3a5c9e2b4d62";

std::uint64_t summary_count(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  return at == std::string::npos ? 0 : std::stoull(text.substr(at + label.size()));
}

// The simulated unit on a pty in the background, until stop().
class BackgroundUnit {
 public:
  BackgroundUnit(const std::string& args, const fs::path& dir) {
    const std::string command = "sh -c 'echo $$; exec " + driftless::test::shell_launcher_prefix() +
                                DRIFTLESS_FIRMWARE_EXE " " + args + "' 2>" + quoted(dir / "unit_stderr.txt");
    pipe_ = popen(command.c_str(), "r");
    if (pipe_ == nullptr) return;
    char line[256];
    if (std::fgets(line, sizeof line, pipe_) != nullptr) pid_ = std::stoi(line);
    if (std::fgets(line, sizeof line, pipe_) != nullptr) {
      std::smatch m;
      const std::string text = line;
      if (std::regex_search(text, m, std::regex(R"(serial: pty (\S+))"))) pty_ = m[1].str();
    }
  }
  ~BackgroundUnit() { stop(); }
  const std::string& pty() const { return pty_; }
  // SIGINT ends the run as Ctrl-C does; what it printed after the pty line is returned.
  std::string stop() {
    if (pipe_ == nullptr) return output_;
    if (pid_ > 0) ::kill(pid_, SIGINT);
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe_) != nullptr) output_ += buffer;
    pclose(pipe_);
    pipe_ = nullptr;
    return output_;
  }

 private:
  FILE* pipe_ = nullptr;
  int pid_ = -1;
  std::string pty_;
  std::string output_;
};

TEST(ToolsSigning, ASignedUnitObeysRecvsSignedCommandsAndNoOneElses) {
  const fs::path dir = scratch_dir();
  write_key(dir / "unit.key", kUnitKey);
  write_key(dir / "other.key", kOtherKey);
  BackgroundUnit unit("--serial pty --signing-key " + quoted(dir / "unit.key") + " --uncalibrated --duration 100000 --quiet",
                      dir);
  ASSERT_FALSE(unit.pty().empty()) << read_text(dir / "unit_stderr.txt");

  // The key's holder: its frames are all accepted and its command obeyed.
  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + unit.pty() + " --signing-key " + quoted(dir / "unit.key") +
                         " --command stop_rotation --duration 2.5 --out " + quoted(dir / "run"),
                     dir),
            0)
      << read_text(dir / "stderr.txt");
  const std::string with_key = read_text(dir / "stdout.txt");
  EXPECT_NE(with_key.find("command stop_rotation: accepted"), std::string::npos) << with_key;
  EXPECT_GT(summary_count(with_key, "frames accepted"), 200u) << with_key;
  EXPECT_EQ(summary_count(with_key, "refused: signature wrong"), 0u) << with_key;
  EXPECT_EQ(summary_count(with_key, "refused: unsigned"), 0u) << with_key;
  const auto status = run::read_status_file(dir / "run" / "status.csv");
  ASSERT_FALSE(status.empty());

  // Another key: nothing of the unit's is taken, so nothing is sent either.
  EXPECT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + unit.pty() + " --signing-key " + quoted(dir / "other.key") +
                         " --command start_rotation --duration 1.5",
                     dir),
            1);
  EXPECT_NE(read_text(dir / "stderr.txt").find("failed their signature check"), std::string::npos)
      << read_text(dir / "stderr.txt");

  // No key: the stream is read (unchecked, and said so), the unsigned command is not obeyed.
  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + unit.pty() + " --command start_rotation --duration 4", dir), 0)
      << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stdout.txt").find("command start_rotation: no answer after 3 attempt(s)"), std::string::npos)
      << read_text(dir / "stdout.txt");
  EXPECT_NE(read_text(dir / "stderr.txt").find("signatures not checked"), std::string::npos);

  const std::string summary = unit.stop();
  EXPECT_NE(summary.find("commands 1 applied, 0 refused, 3 unauthenticated (signed stream, signed commands only)"),
            std::string::npos)
      << summary;
}

// CRC-16 lets about one damaged frame in 65 536 through. Such a frame, made on purpose here (a
// sample's gyro changed and the CRC made to match), reaches corrected.csv through a reader without
// the key, and is refused and counted by one with it.
TEST(ToolsSigning, ADamagedFrameWhoseCrcMatchesIsStoppedByTheSignature) {
  const fs::path dir = scratch_dir();
  write_key(dir / "unit.key", kUnitKey);
  ASSERT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --signing-key " + quoted(dir / "unit.key") +
                         " --uncalibrated --duration 5 --quiet --record " + quoted(dir / "unit.tlog"),
                     dir),
            0)
      << read_text(dir / "stderr.txt");

  std::ifstream in(dir / "unit.tlog", std::ios::binary);
  mav::TlogReader reader(in);
  mav::TlogRecord record;
  std::vector<std::uint8_t> capture;
  std::size_t highres_seen = 0;
  std::uint64_t damaged_time_usec = 0;
  while (reader.next(record) == mav::TlogReader::Status::record) {
    std::vector<std::uint8_t> bytes = record.frame_bytes;
    ASSERT_TRUE(record.frame && record.frame->is_signed());
    if (record.frame->message_id == mav::msg::HighresImu::info.id && ++highres_seen == 300) {
      damaged_time_usec = mav::decode<mav::msg::HighresImu>(*record.frame)->time_usec;
      bytes[mav::header_length_v2 + 8 + 12 + 1] ^= 0x20;  // xgyro (after time_usec and three accel floats)
      const std::size_t crc_at = mav::header_length_v2 + record.frame->payload_length;
      mav::Crc16Mcrf4xx crc;
      crc.add(std::span<const std::uint8_t>(bytes).subspan(1, crc_at - 1));
      crc.add(mav::msg::HighresImu::info.crc_extra);
      bytes[crc_at] = static_cast<std::uint8_t>(crc.value() & 0xFF);
      bytes[crc_at + 1] = static_cast<std::uint8_t>(crc.value() >> 8);
    }
    capture.insert(capture.end(), bytes.begin(), bytes.end());
  }
  ASSERT_GT(highres_seen, 300u);
  write_bytes(dir / "capture.bin", capture);

  const auto row_at = [&](const fs::path& run_dir) -> std::optional<run::CorrectedRow> {
    for (const auto& row : run::read_corrected_file(run_dir / "corrected.csv"))
      if (row.t_s == static_cast<double>(damaged_time_usec) / 1e6) return row;
    return std::nullopt;
  };
  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "capture.bin") + " --out " + quoted(dir / "unchecked"), dir), 0);
  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "unit.tlog") + " --out " + quoted(dir / "sent"), dir), 0);
  const auto unchecked = row_at(dir / "unchecked");
  const auto sent = row_at(dir / "sent");
  ASSERT_TRUE(unchecked && sent);
  EXPECT_NE(unchecked->gyro_radps[0], sent->gyro_radps[0]) << "the damaged sample got through CRC-16";

  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "capture.bin") + " --signing-key " + quoted(dir / "unit.key") +
                         " --out " + quoted(dir / "checked") + " --tlog " + quoted(dir / "checked.tlog"),
                     dir),
            0)
      << read_text(dir / "stderr.txt");
  const std::string summary = read_text(dir / "stdout.txt");
  EXPECT_EQ(summary_count(summary, "refused: signature wrong"), 1u) << summary;
  EXPECT_FALSE(row_at(dir / "checked").has_value());
  EXPECT_EQ(run::read_corrected_file(dir / "checked" / "corrected.csv").size(),
            run::read_corrected_file(dir / "sent" / "corrected.csv").size() - 1);

  // recv's own tlog keeps the signatures: read again with the key, every frame is accepted.
  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "checked.tlog") + " --signing-key " + quoted(dir / "unit.key"), dir),
            0);
  const std::string again = read_text(dir / "stdout.txt");
  EXPECT_EQ(summary_count(again, "frames accepted"), summary_count(summary, "frames accepted")) << again;
  EXPECT_EQ(summary_count(again, "refused: signature wrong"), 0u) << again;
}

// The signing timestamps of a recording, as a keyed parser reads them.
std::vector<std::uint64_t> signing_timestamps(const fs::path& tlog, const mav::SigningKey& key) {
  std::ifstream in(tlog, std::ios::binary);
  mav::TlogReader reader(in);
  reader.set_signing_key(key);
  mav::TlogRecord record;
  std::vector<std::uint64_t> out;
  while (reader.next(record) == mav::TlogReader::Status::record)
    if (record.frame && record.frame->signature_verified) out.push_back(record.frame->signing_timestamp);
  return out;
}

// A restarted unit must not sign (or accept) below what it used before the restart, or a command
// captured before it could be replayed after it. The simulated unit starts its clock at the same
// time on every run, so without its state folder the second run repeats the first's timestamps.
TEST(ToolsSigning, ARestartedUnitNeverSignsBelowWhatItUsedBefore) {
  const fs::path dir = scratch_dir();
  write_key(dir / "unit.key", kUnitKey);
  const mav::SigningKey key = *mav::parse_signing_key_hex(kUnitKey);
  const std::string unit = DRIFTLESS_FIRMWARE_EXE " --uncalibrated --duration 20 --quiet --signing-key " + quoted(dir / "unit.key");
  for (const char* run : {"a", "b"}) {
    ASSERT_EQ(run_tool(unit + " --state-dir " + quoted(dir) + " --record " + quoted(dir / (std::string(run) + ".tlog")), dir), 0)
        << read_text(dir / "stderr.txt");
  }
  ASSERT_EQ(run_tool(unit + " --record " + quoted(dir / "stateless.tlog"), dir), 0);
  const auto a = signing_timestamps(dir / "a.tlog", key);
  const auto b = signing_timestamps(dir / "b.tlog", key);
  const auto stateless = signing_timestamps(dir / "stateless.tlog", key);
  ASSERT_GT(a.size(), 1000u);
  ASSERT_GT(b.size(), 1000u);
  EXPECT_GT(b.front(), a.back());
  EXPECT_NE(read_text(dir / "unit-state").find("signing_timestamp " + std::to_string(b.back())), std::string::npos)
      << read_text(dir / "unit-state");
  EXPECT_EQ(stateless.front(), a.front());  // what the state folder prevents
}

TEST(ToolsSigning, ABadKeyFileOrACommandForAFileIsRefusedReadably) {
  const fs::path dir = scratch_dir();
  std::ofstream(dir / "short.key") << "abcd\n";
  EXPECT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --signing-key " + quoted(dir / "short.key") + " --uncalibrated --duration 1", dir),
            1);
  EXPECT_NE(read_text(dir / "stderr.txt").find("64 hexadecimal digits expected"), std::string::npos)
      << read_text(dir / "stderr.txt");
  write_bytes(dir / "empty.bin", {0x00});
  EXPECT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "empty.bin") + " --command stop_rotation", dir), 2);
  EXPECT_NE(read_text(dir / "stderr.txt").find("--command needs a serial port"), std::string::npos);
  EXPECT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "empty.bin") + " --command spin_faster", dir), 2);
  EXPECT_NE(read_text(dir / "stderr.txt").find("unknown command 'spin_faster'"), std::string::npos);
}

}  // namespace
}  // namespace driftless::tools_test
