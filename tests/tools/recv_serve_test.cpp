// driftless-recv --serve on a recorded file: the page, its scripts and the event stream are
// served, and after the file ends the page keeps its final state until the program is stopped.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <regex>
#include <thread>

#include "tools_test_support.hpp"
// After Eigen (in the support header): httplib.h brings <resolv.h>, whose _res macro breaks
// Eigen's templates that name a parameter _res.
#include <httplib.h>

namespace driftless::tools_test {
namespace {

// Waits up to `timeout` for `pattern` in the file at `path`.
std::optional<std::smatch> wait_for_line(const fs::path& path, const std::regex& pattern, std::chrono::seconds timeout,
                                         std::string& text) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    text = read_text(path);
    std::smatch m;
    if (std::regex_search(text, m, pattern)) return m;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return std::nullopt;
}

TEST(ToolsRecvServe, AFileIsServedAndItsFinalStateKeptUntilStopped) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(2400, 4);  // 12 s
  write_bytes(dir / "run.tlog", tlog_bytes(s));
  // In the background; its status is written when it ends.
  const std::string command = "( " + driftless::test::shell_launcher_prefix() + DRIFTLESS_RECV_EXE " " +
                              quoted(dir / "run.tlog") + " --serve 0 --out " + quoted(dir / "run") + " >" +
                              quoted(dir / "stdout.txt") + " 2>" + quoted(dir / "stderr.txt") + " & p=$!; echo $p >" +
                              quoted(dir / "pid.txt") + "; wait $p; echo $? >" + quoted(dir / "status.txt") + " ) &";
  ASSERT_EQ(std::system(command.c_str()), 0);

  std::string out;
  const auto kept = wait_for_line(dir / "stdout.txt", std::regex(R"(keeps the final state at http://127\.0\.0\.1:(\d+)/)"),
                                  std::chrono::seconds(60), out);
  ASSERT_TRUE(kept) << out << read_text(dir / "stderr.txt");
  EXPECT_NE(out.find("live view at http://127.0.0.1:"), std::string::npos) << out;
  EXPECT_NE(out.find("end of tlog"), std::string::npos) << out;  // the summary comes first
  const int port = std::stoi((*kept)[1].str());

  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(10);
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<title>driftless live</title>"), std::string::npos);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  for (const char* script : {"/live.js", "/uPlot.iife.min.js", "/live.css", "/uPlot.min.css"}) {
    const auto r = client.Get(script);
    ASSERT_TRUE(r) << script;
    EXPECT_EQ(r->status, 200) << script;
    EXPECT_GT(r->body.size(), 1000u) << script;
  }
  EXPECT_EQ(client.Get("/no-such-page")->status, 404);

  // The first event holds the whole history and the state after the end of the file.
  std::string event;
  client.Get("/events", [&](const char* data, std::size_t length) {
    event.append(data, length);
    return event.find("\n\n") == std::string::npos;  // stop after one event
  });
  ASSERT_EQ(event.rfind("data: {", 0), 0u) << event.substr(0, 200);
  EXPECT_NE(event.find("\"ended\":\"end of tlog (" + std::to_string(s.frames.size()) + " records)\""), std::string::npos)
      << event.substr(event.find("\"state\""));
  EXPECT_NE(event.find("\"frames\":" + std::to_string(s.frames.size())), std::string::npos);
  EXPECT_NE(event.find("\"t_s\":12.995"), std::string::npos) << event.substr(event.find("\"state\""));

  // Still serving: then SIGTERM ends it, with status 0 and the recording complete.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_TRUE(client.Get("/"));
  EXPECT_FALSE(fs::exists(dir / "status.txt"));
  const int pid = std::stoi(read_text(dir / "pid.txt"));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  std::string status;
  ASSERT_TRUE(wait_for_line(dir / "status.txt", std::regex(R"((\d+)\n)"), std::chrono::seconds(20), status));
  EXPECT_EQ(status, "0\n") << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "run" / "corrected.csv").find("\n12.995,"), std::string::npos);
}

// A page holds a server thread while its event stream is open: beyond six open streams a page is
// told to come back later (503), and the page itself still loads.
TEST(ToolsRecvServe, OpenEventStreamsAreCappedAndPagesStillLoad) {
  const fs::path dir = scratch_dir();
  write_bytes(dir / "run.tlog", tlog_bytes(make_stream(400, 4)));
  const std::string command = "( " + driftless::test::shell_launcher_prefix() + DRIFTLESS_RECV_EXE " " +
                              quoted(dir / "run.tlog") + " --serve 0 >" + quoted(dir / "stdout.txt") + " 2>" +
                              quoted(dir / "stderr.txt") + " & p=$!; echo $p >" + quoted(dir / "pid.txt") + "; wait $p; echo $? >" +
                              quoted(dir / "status.txt") + " ) &";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::string out;
  const auto kept = wait_for_line(dir / "stdout.txt", std::regex(R"(keeps the final state at http://127\.0\.0\.1:(\d+)/)"),
                                  std::chrono::seconds(60), out);
  ASSERT_TRUE(kept) << out;
  const int port = std::stoi((*kept)[1].str());

  std::atomic<bool> done{false};
  std::atomic<int> streaming{0};
  std::vector<std::thread> pages;
  for (int k = 0; k < 6; ++k) {
    pages.emplace_back([&] {
      httplib::Client client("127.0.0.1", port);
      bool counted = false;
      client.Get("/events", [&](const char*, std::size_t) {
        if (!counted) ++streaming;
        counted = true;
        return !done;
      });
    });
  }
  for (int k = 0; k < 200 && streaming < 6; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  EXPECT_EQ(streaming, 6);
  httplib::Client client("127.0.0.1", port);
  const auto seventh = client.Get("/events");
  ASSERT_TRUE(seventh);
  EXPECT_EQ(seventh->status, 503);
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  done = true;
  for (auto& t : pages) t.join();

  ASSERT_EQ(::kill(std::stoi(read_text(dir / "pid.txt")), SIGTERM), 0);
  std::string status;
  ASSERT_TRUE(wait_for_line(dir / "status.txt", std::regex(R"((\d+)\n)"), std::chrono::seconds(20), status));
  EXPECT_EQ(status, "0\n");
}

// Refused at once (a file without one frame of ours): the live view started, and stops at once
// too, every time (httplib's stop() did nothing before its listen loop ran: 28 of 40 such runs hung).
TEST(ToolsRecvServe, AnInputRefusedAtOnceEndsTheServerToo) {
  const fs::path dir = scratch_dir();
  std::ofstream(dir / "text.tlog") << "no MAVLink here\n";
  for (int k = 0; k < 15; ++k) {
    ASSERT_EQ(run_tool("timeout -k 5 20 " DRIFTLESS_RECV_EXE " " + quoted(dir / "text.tlog") + " --serve 0", dir), 1)
        << "run " << k << " (124: it hung): " << read_text(dir / "stderr.txt");
  }
}

TEST(ToolsRecvServe, AnAddressThatCannotBeBoundIsABadInputNamedAsSuch) {
  const fs::path dir = scratch_dir();
  write_bytes(dir / "run.tlog", tlog_bytes(make_stream(40, 4)));
  // TEST-NET-1 (RFC 5737) is no address of this machine.
  EXPECT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "run.tlog") + " --serve 192.0.2.1:8080", dir), 1);
  EXPECT_NE(read_text(dir / "stderr.txt").find("--serve 192.0.2.1:8080: cannot listen there"), std::string::npos)
      << read_text(dir / "stderr.txt");
  EXPECT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "run.tlog") + " --serve 70000", dir), 2);
  EXPECT_NE(read_text(dir / "stderr.txt").find("port must be a number from 0 to 65535"), std::string::npos)
      << read_text(dir / "stderr.txt");
}

}  // namespace
}  // namespace driftless::tools_test
