// driftless-recv: watch the unit's MAVLink stream live and record it as a run folder (CSV) and/or
// a tlog, and with --serve show it live in a browser. Exit status: 0 success, 1 bad input (no
// source, no frames, the --serve address cannot be bound), 2 bad command line, 3 output could not
// be written.
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "driftless/cli/cli.hpp"
#include "driftless/cli/number_checks.hpp"
#include "driftless/csv/csv_error.hpp"
#include "driftless/runfiles/recorded_stream.hpp"
#include "live_feed.hpp"
#include "live_view.hpp"
#include "port_receiver.hpp"
#include "command_sender.hpp"
#include "driftless/firmware/signing_key_file.hpp"
#include "receive_summary.hpp"
#include "reception_view.hpp"
#include "run_recorder.hpp"
#include "serve_address.hpp"
#include "signature_gate.hpp"
#include "stop_signal.hpp"

namespace {

using namespace driftless;
namespace fs = std::filesystem;

constexpr const char* kProgram = "driftless-recv";

struct Settings {
  std::string source;
  int baud = 921600;
  std::string out_dir;
  std::string tlog;
  double duration_s = 0.0;
  double idle_timeout_s = 5.0;
  std::optional<recv::ServeAddress> serve;
  std::string signing_key_path;
  std::vector<std::string> commands;
};

bool is_port(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISCHR(info.st_mode);
}

std::uint64_t unix_time_us() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

void describe_command_line(CLI::App& app, Settings& s) {
  app.add_option("SOURCE", s.source, "serial port or pseudo-terminal (/dev/ttyUSB0, /dev/pts/3), or a recorded file "
                                     "(.tlog, or a raw byte capture)")
      ->required();
  app.add_option("--baud", s.baud, "baud rate of a serial port")->capture_default_str();
  app.add_option("--out", s.out_dir, "folder for corrected.csv, bias.csv, raw.csv and status.csv");
  app.add_option("--tlog", s.tlog, "also write every frame to this tlog");
  app.add_option("--duration", s.duration_s, "stop after this many seconds of wall time (port; 0: no limit)")
      ->check(cli::non_negative_number());
  app.add_option("--idle-timeout", s.idle_timeout_s, "stop when the port is silent this many seconds (0: never)")
      ->check(cli::non_negative_number())
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--serve",
         [&s](const std::string& text) {
           std::string error;
           s.serve = recv::parse_serve_address(text, error);
           if (!s.serve) throw CLI::ValidationError("--serve", error);
         },
         "show the stream live in a browser at http://ADDR:PORT/ (ADDR 127.0.0.1 when left out; PORT 0: any free "
         "port; the URL is printed); with a file as SOURCE the page keeps its final state until Ctrl-C")
      ->type_name("[ADDR:]PORT");
  app.add_option("--signing-key", s.signing_key_path,
                 "the unit's MAVLink signing key file (64 hex digits): only frames signed with it are used, and "
                 "--command signs with it");
  app.add_option("--command", s.commands,
                 "port only, repeatable: send a command to the unit once its HEARTBEAT arrives, in order, and report "
                 "its answer; " + recv::unit_command_names())
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check([](const std::string& text) {
        std::string error;
        return recv::parse_unit_command(text, error) ? std::string{} : error;
      });
  app.footer(
      "Examples:\n"
      "  driftless-recv /dev/ttyUSB0 --baud 921600 --out run1 --tlog run1/stream.tlog   (Ctrl-C to stop)\n"
      "  driftless-recv run1/stream.tlog --out run1-again\n"
      "  driftless-recv /dev/ttyUSB0 --serve 8080 --out run2   (then open http://127.0.0.1:8080/)\n"
      "  driftless-recv /dev/ttyUSB0 --signing-key signing.key --command stop_rotation --duration 5\n"
      "The live status line (stderr, terminals only) shows frame rate, CRC errors, sequence gaps, unit time,\n"
      "notable output flags, the calibration, the largest bias sigma and the current bias estimates in deg/h\n"
      "and mg; a summary of everything dropped is printed at the end.");
}

void check_source(const Settings& s) {
  if (!is_port(s.source) && !fs::is_regular_file(s.source))
    throw cli::Stop{cli::kBadInput, s.source + ": no such serial port or file"};
}

void open_outputs(const Settings& s, std::optional<recv::RunRecorder>& recorder) {
  std::optional<fs::path> out_dir;
  std::optional<fs::path> tlog_path;
  if (!s.out_dir.empty()) out_dir = s.out_dir;
  if (!s.tlog.empty()) tlog_path = s.tlog;
  try {
    recorder.emplace(out_dir, tlog_path);
  } catch (const std::exception& e) {
    throw cli::Stop{cli::kBadOutput, e.what()};
  }
}

struct Reception {
  mav::ParserStats stats;
  std::string end_reason;
  std::vector<std::string> warnings;
};

// What the command line asks of the link beside reading it: the key, the commands.
struct LinkParts {
  recv::SignatureGate gate;
  recv::CommandSender commands;
};

LinkParts link_parts(const Settings& s) {
  std::optional<mav::SigningKey> key;
  if (!s.signing_key_path.empty()) {
    const fw::SigningKeyLoad load = fw::load_signing_key_file(s.signing_key_path);
    if (!load.key) throw cli::Stop{cli::kBadInput, "--signing-key: " + load.error};
    key = load.key;
  }
  std::vector<recv::UnitCommand> commands;
  for (const std::string& text : s.commands) {
    std::string error;
    commands.push_back(*recv::parse_unit_command(text, error));  // the option's check refused bad ones
  }
  return {recv::SignatureGate(key), recv::CommandSender(std::move(commands), key)};
}

Reception receive_from_port(const Settings& s, recv::RunRecorder& recorder, recv::ReceptionView& view, LinkParts& link) {
  recv::PortOptions port{s.source, s.baud, s.duration_s, s.idle_timeout_s};
  recv::PortResult r = recv::receive_from_port(port, recorder, view, link.gate, link.commands);
  if (r.error) {
    view.close();
    throw cli::Stop{cli::kBadInput, *r.error};
  }
  return {r.stats, r.end_reason, {}};
}

// Thrown out of the reading callback when a stop signal came (--serve installs the handlers).
struct ReadingStopped {
  std::string reason;
};

Reception receive_from_file(const Settings& s, recv::RunRecorder& recorder, recv::ReceptionView& view,
                            recv::SignatureGate& gate) {
  mav::ParserStats running{};
  try {
    const auto on_frame = [&](const mav::Frame& frame, std::uint64_t stamp_us) {
      if (const auto stop = recv::stop_requested()) throw ReadingStopped{*stop};
      if (!gate.admit(frame)) return;
      recorder.on_frame(frame, stamp_us != 0 ? stamp_us : unix_time_us());
      ++running.frames_ok;
      view.update(running, recorder.rows());
    };
    const run::RecordingRead r = run::read_recording(s.source, on_frame, gate.key());
    return {r.stats,
            std::string("end of ") +
                (r.format == run::RecordingFormat::tlog ? "tlog (" + std::to_string(r.records) + " records)" : "raw byte capture"),
            r.warnings};
  } catch (const ReadingStopped& stopped) {
    // What was read so far is kept and written; the summary says the file was not read to its end.
    return {running, stopped.reason + " before the end of the file", {}};
  }
}

// Receives the whole stream into the recorder; a write failure is bad output, a read failure bad input.
Reception receive(const Settings& s, recv::RunRecorder& recorder, recv::LiveFeed* live, LinkParts& link) {
  recv::ReceptionView view(live);
  try {
    Reception r = is_port(s.source) ? receive_from_port(s, recorder, view, link)
                                    : receive_from_file(s, recorder, view, link.gate);
    recorder.finish();
    view.update(r.stats, recorder.rows(), true);
    view.close();
    if (live != nullptr) live->end(r.end_reason);
    return r;
  } catch (const csv::CsvError& e) {
    view.close();
    throw cli::Stop{cli::kBadOutput, e.what()};
  } catch (const std::runtime_error& e) {
    view.close();
    throw cli::Stop{cli::kBadInput, e.what()};
  }
}

int report_reception(const Settings& s, const Reception& r, recv::RunRecorder& recorder, const LinkParts& link) {
  std::printf("driftless-recv: %s: %s\n", s.source.c_str(), r.end_reason.c_str());
  std::printf("%s", recv::receive_summary(r.stats, recorder.rows().counts()).c_str());
  std::printf("%s", link.gate.summary(r.stats).c_str());
  for (const std::string& outcome : link.commands.outcomes()) std::printf("%s\n", outcome.c_str());
  for (const auto& w : r.warnings) cli::report(kProgram, "warning: " + w);
  if (const std::string w = link.gate.unchecked_warning(r.stats); !w.empty()) cli::report(kProgram, "warning: " + w);
  if (r.stats.frames_ok == 0 && r.stats.signature_errors > 0) {
    recorder.discard();
    std::printf("written: nothing (no frame signed with the key)\n");
    throw cli::Stop{cli::kBadInput, s.source + ": " + std::to_string(r.stats.signature_errors) +
                                        " signed frames failed their signature check: is " + s.signing_key_path +
                                        " the unit's key?"};
  }
  if (r.stats.frames_ok == 0) {
    // Refused input leaves no empty files behind to be mistaken for a recording.
    recorder.discard();
    std::printf("written: nothing (no frame received)\n");
    throw cli::Stop{cli::kBadInput, s.source + ": no MAVLink 2 frame of the driftless dialect was received"};
  }
  if (link.gate.key() && link.gate.counts().accepted == 0) {
    recorder.discard();
    std::printf("written: nothing (no frame signed with the key)\n");
    throw cli::Stop{cli::kBadInput, s.source + ": no frame was signed with the key in " + s.signing_key_path};
  }
  std::printf("written:\n%s", recorder.written_text().c_str());
  return cli::kSuccess;
}

int receive_stream(const Settings& s) {
  check_source(s);
  if (!s.commands.empty() && !is_port(s.source))
    throw cli::Stop{cli::kBadCommandLine, "--command needs a serial port or pseudo-terminal as SOURCE, not a file"};
  LinkParts link = link_parts(s);
  std::optional<recv::RunRecorder> recorder;
  if (!s.serve) {
    open_outputs(s, recorder);
    const Reception reception = receive(s, *recorder, nullptr, link);
    return report_reception(s, reception, *recorder, link);
  }

  recv::LiveFeed feed(s.source);
  // Listening first: an address that cannot be bound leaves no empty output files behind.
  const std::unique_ptr<recv::LiveView> view = recv::start_live_view(feed, *s.serve);
  open_outputs(s, recorder);
  recorder->also_send_rows_to(&feed);
  recv::install_stop_handlers();
  std::printf("driftless-recv: live view at %s\n", view->url().c_str());
  std::fflush(stdout);  // a script waiting for the URL reads it now, not at exit
  const Reception reception = receive(s, *recorder, &feed, link);
  const int status = report_reception(s, reception, *recorder, link);
  if (!is_port(s.source) && !recv::stop_requested()) {
    std::printf("driftless-recv: the live view keeps the final state at %s until Ctrl-C\n", view->url().c_str());
    std::fflush(stdout);
    recv::wait_for_stop_signal();
  }
  view->stop();
  return status;
}

}  // namespace

constexpr const char* kDescription =
    "Receive the driftless unit's MAVLink stream: show it live, record it as CSV and/or tlog.";

int main(int argc, char** argv) {
  return cli::run_main<Settings>(kProgram, kDescription, argc, argv, describe_command_line, receive_stream);
}
