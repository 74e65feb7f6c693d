// Power cuts and kill -9 (issue 15, item 4): a writer cut off at any moment leaves files that are
// byte prefixes of what an uninterrupted run writes, and every reader gives every complete record
// or row and says where the torn one is. The simulated unit is deterministic, so the same run
// uninterrupted is the reference.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include "driftless/csv/csv_reader.hpp"
#include "driftless/csv/csv_writer.hpp"
#include "driftless/csv/periodic_sync.hpp"
#include "driftless/runfiles/run_readers.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

std::string bytes_of(const fs::path& path) { return read_text(path); }

// `cut` is a byte prefix of `whole` and shorter (the writer really was cut off).
void expect_prefix(const fs::path& cut, const fs::path& whole) {
  const std::string a = bytes_of(cut);
  const std::string b = bytes_of(whole);
  ASSERT_LE(a.size(), b.size()) << cut;
  EXPECT_EQ(b.compare(0, a.size(), a), 0) << cut << " is not what the uninterrupted run wrote";
}

// The complete tlog records in the first `size` bytes of a tlog, and where the last one ends.
struct CompleteRecords {
  std::size_t count = 0;
  std::size_t end = 0;
};
CompleteRecords complete_records_within(const fs::path& tlog, std::size_t size) {
  std::ifstream in(tlog, std::ios::binary);
  mav::TlogReader reader(in);
  mav::TlogRecord record;
  CompleteRecords complete;
  while (reader.next(record) == mav::TlogReader::Status::record) {
    const std::size_t end = record.file_offset + mav::tlog_timestamp_length + record.frame_bytes.size();
    if (end > size) break;
    ++complete.count;
    complete.end = end;
  }
  return complete;
}

std::uint64_t summary_count(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  return at == std::string::npos ? 0 : std::stoull(text.substr(at + label.size()));
}

TEST(ToolsPowerCut, ARecordingKilledAtAnyMomentGivesEveryCompleteRecord) {
  const fs::path dir = scratch_dir();
  const std::string run = DRIFTLESS_FIRMWARE_EXE " --uncalibrated --duration 1200 --seed 3 --quiet --record ";
  ASSERT_EQ(run_tool(run + quoted(dir / "whole.tlog"), dir), 0) << read_text(dir / "stderr.txt");
  int cut_inside_a_record = 0;
  int cuts_examined = 0;
  for (const char* after : {"0.15", "0.4", "0.9", "1.5"}) {
    SCOPED_TRACE(after);
    const fs::path cut = dir / (std::string("cut_") + after + ".tlog");
    run_tool(std::string("timeout -s KILL ") + after + " " + run + quoted(cut), dir);  // 137: killed
    // Killed before it opened the file or before its first write reached it (a loaded machine), or
    // after the run ended: nothing to recover, or nothing cut.
    if (!fs::exists(cut)) continue;
    const std::size_t size = fs::file_size(cut);
    if (size == 0 || size == fs::file_size(dir / "whole.tlog")) continue;
    ++cuts_examined;
    expect_prefix(cut, dir / "whole.tlog");
    ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(cut) + " --out " + quoted(dir / "out"), dir), 0)
        << read_text(dir / "stderr.txt");
    const std::string summary = read_text(dir / "stdout.txt");
    const CompleteRecords complete = complete_records_within(dir / "whole.tlog", size);
    EXPECT_EQ(summary_count(summary, "frames delivered"), complete.count) << summary;
    // A cut inside a record is said, naming the byte; one on a record boundary leaves nothing to say.
    const bool said = read_text(dir / "stderr.txt").find("tlog truncated at byte " + std::to_string(complete.end)) !=
                      std::string::npos;
    EXPECT_EQ(said, complete.end != size) << read_text(dir / "stderr.txt");
    if (complete.end != size) ++cut_inside_a_record;
  }
  EXPECT_GE(cuts_examined, 1) << "no kill landed inside the run: the test examined nothing";
  std::printf("kills that tore a record (reported): %d of %d\n", cut_inside_a_record, cuts_examined);
}

TEST(ToolsPowerCut, RecvKilledAtAnyMomentLeavesPrefixesAndTheReadersSayWhereTheyTear) {
  const fs::path dir = scratch_dir();
  ASSERT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --uncalibrated --duration 900 --seed 5 --quiet --record " +
                         quoted(dir / "unit.tlog"), dir),
            0);
  const std::string recv = DRIFTLESS_RECV_EXE " " + quoted(dir / "unit.tlog") + " --out ";
  ASSERT_EQ(run_tool(recv + quoted(dir / "whole") + " --tlog " + quoted(dir / "whole" / "s.tlog"), dir), 0);
  for (const char* after : {"0.2", "0.5"}) {
    SCOPED_TRACE(after);
    const fs::path cut = dir / (std::string("cut_") + after);
    run_tool(std::string("timeout -s KILL ") + after + " " + recv + quoted(cut) + " --tlog " + quoted(cut / "s.tlog"), dir);
    for (const char* file : {"corrected.csv", "bias.csv", "raw.csv", "status.csv", "s.tlog"}) {
      SCOPED_TRACE(file);
      ASSERT_TRUE(fs::exists(cut / file));
      expect_prefix(cut / file, dir / "whole" / file);
      if (fs::path(file).extension() == ".csv") {
        EXPECT_FALSE(read_text(cut / file).empty()) << "the header is written at once";
      }
    }
    // Every complete row is read; a torn last one is left out and said.
    std::vector<std::string> notes;
    const auto rows = run::read_raw_file(cut / "raw.csv", &notes);
    const std::string text = read_text(cut / "raw.csv");
    const auto complete_lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    EXPECT_EQ(rows.size(), complete_lines - 1);  // the header
    const bool torn = !text.empty() && text.back() != '\n';
    EXPECT_EQ(notes.size(), torn ? 1u : 0u);
    if (torn) {
      EXPECT_NE(notes[0].find("its writer was cut off"), std::string::npos) << notes[0];
    }
  }
}

TEST(ToolsPowerCut, ACutOffLastRowIsLeftOutAndSaidAnEarlierRaggedOneRefused) {
  const std::string header = "t_s,a,b\n";
  {
    csv::CsvReader reader(csv::CsvText{header + "1,2,3\n2,3,4", "hand.csv"});  // no final line break
    std::size_t rows = 0;
    while (reader.next_row()) ++rows;
    EXPECT_EQ(rows, 2u);  // a hand-made file's complete last row counts
    EXPECT_FALSE(reader.torn_tail());
  }
  {
    csv::CsvReader reader(csv::CsvText{header + "1,2,3\n2,3", "torn.csv"});
    std::size_t rows = 0;
    while (reader.next_row()) ++rows;
    EXPECT_EQ(rows, 1u);
    ASSERT_TRUE(reader.torn_tail());
    EXPECT_EQ(reader.torn_tail()->line, 3u);
    EXPECT_EQ(reader.torn_tail()->bytes, 3u);
  }
  {
    csv::ReaderOptions ours;
    ours.rows_end_with_newline = true;  // its last number may be cut short: "2,3,4" of "2,3,45"
    csv::CsvReader reader(csv::CsvText{header + "1,2,3\n2,3,4", "ours.csv"}, ours);
    std::size_t rows = 0;
    while (reader.next_row()) ++rows;
    EXPECT_EQ(rows, 1u);
    EXPECT_TRUE(reader.torn_tail());
  }
  csv::CsvReader ragged(csv::CsvText{header + "1,2\n2,3,4\n", "ragged.csv"});
  EXPECT_THROW(ragged.next_row(), csv::CsvError);  // damage inside the file is no torn tail
}

TEST(ToolsPowerCut, WithZeroIntervalsEveryRowIsOnTheDiskAsItIsWritten) {
  const fs::path dir = scratch_dir();
  const fs::path path = dir / "t.csv";
  std::ofstream out(path, std::ios::binary);
  csv::PeriodicSync sync(path, csv::SyncIntervals{std::chrono::milliseconds(0), std::chrono::milliseconds(0)});
  std::size_t written = 0;
  for (int i = 0; i < 5; ++i) {
    const std::string row = "1.5,2.5," + std::to_string(i) + "\n";
    out << row;
    written += row.size();
    sync.after_write(out);
    EXPECT_EQ(fs::file_size(path), written);
  }
  sync.wait_for_syncs();
  EXPECT_GE(sync.syncs(), 1u);  // asked of the sync thread, which may do several requests at once
  EXPECT_LE(sync.syncs(), 5u);
}

}  // namespace
}  // namespace driftless::tools_test
