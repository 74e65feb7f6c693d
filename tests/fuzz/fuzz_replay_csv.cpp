// driftless-replay's raw.csv input (replay_inputs.cpp over the run-folder reader and the CSV
// reader) on arbitrary text, strict and with --skip-bad-rows. Checked: only csv::CsvError escapes;
// the strict read delivers a prefix of the skipping read, bit for bit; with skipping, delivered and
// skipped rows and a torn last line (left out: its writer was cut off) add up to the non-blank data
// lines; sample indices count up from 1; an error names
// the table.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "driftless/csv/csv_error.hpp"
#include "driftless/csv/csv_reader.hpp"
#include "driftless/runfiles/run_readers.hpp"
#include "fuzz_check.hpp"
#include "replay_inputs.hpp"

namespace {

using namespace driftless;

// Data lines as the reader sees them: split at '\n', one trailing '\r' dropped, blank = only spaces
// and tabs; the header is the first line.
std::size_t non_blank_data_lines(std::string_view text) {
  std::size_t count = 0;
  std::size_t line = 0;
  while (!text.empty()) {
    const auto cut = text.find('\n');
    std::string_view row = text.substr(0, cut);
    text = cut == std::string_view::npos ? std::string_view{} : text.substr(cut + 1);
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    if (++line == 1) continue;
    if (row.find_first_not_of(" \t") != std::string_view::npos) ++count;
  }
  return count;
}

struct Read {
  std::vector<std::uint64_t> t_bits;
  std::size_t skipped = 0;
  bool failed = false;
  bool header_failed = false;
  bool torn_tail = false;  // a last line without its line break, left out (its writer was cut off)
};

Read read(const csv::CsvText& table, bool skip_bad_rows) {
  Read r;
  std::uint64_t expected_index = 1;
  try {
    run::RawReader reader(table, run::ReadOptions{.skip_bad_rows = skip_bad_rows});
    const replay::InputReport report = replay::read_csv_samples(reader, [&](const run::RawRow& row, std::uint64_t index) {
      FUZZ_CHECK(index == expected_index++, "sample indices count up from 1");
      r.t_bits.push_back(std::bit_cast<std::uint64_t>(row.t_s));
    });
    FUZZ_CHECK(report.samples == r.t_bits.size(), "the report counts the samples delivered");
    r.skipped = report.skipped.count;
    r.torn_tail = report.skipped.torn_tail.has_value();
    FUZZ_CHECK(skip_bad_rows || r.skipped == 0, "nothing is skipped unless asked");
  } catch (const csv::CsvError& e) {
    FUZZ_CHECK(std::string(e.what()).find(table.name) == 0, "an error starts with the table's name");
    r.failed = true;
    r.header_failed = e.line() <= 1;
  }
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const csv::CsvText table{std::string(reinterpret_cast<const char*>(data), size), "fuzz/raw.csv"};
  const Read strict = read(table, false);
  const Read skipping = read(table, true);
  if (skipping.failed) {
    FUZZ_CHECK(skipping.header_failed && strict.failed, "skipping fails only on the header, as the strict read does");
    return 0;
  }
  FUZZ_CHECK(strict.t_bits.size() <= skipping.t_bits.size(), "the strict read is not longer");
  for (std::size_t i = 0; i < strict.t_bits.size(); ++i)
    FUZZ_CHECK(strict.t_bits[i] == skipping.t_bits[i], "the strict read is a prefix of the skipping read");
  const std::size_t lines = non_blank_data_lines(table.text);
  FUZZ_CHECK(strict.torn_tail == skipping.torn_tail || strict.failed, "both reads see the same torn tail");
  FUZZ_CHECK(skipping.t_bits.size() + skipping.skipped + (skipping.torn_tail ? 1 : 0) == lines,
             "every non-blank data line is delivered, skipped or the torn tail");
  FUZZ_CHECK(strict.failed == (skipping.skipped > 0), "the strict read fails exactly when a row had to be skipped");
  return 0;
}
