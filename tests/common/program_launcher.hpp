#pragma once
// Tests that start one of the project's programs start it through the build's launcher: nothing
// on a native build, the cross build's qemu-user (CMAKE_CROSSCOMPILING_EMULATOR, passed in as
// DRIFTLESS_TEST_LAUNCHER, words separated by spaces) otherwise. Without a binfmt_misc
// registration the kernel cannot exec a foreign binary, so the test has to name the emulator.
#include <sstream>
#include <string>
#include <vector>

#ifndef DRIFTLESS_TEST_LAUNCHER
#define DRIFTLESS_TEST_LAUNCHER ""
#endif

namespace driftless::test {

inline std::vector<std::string> launcher_words() {
  std::vector<std::string> words;
  std::istringstream in(DRIFTLESS_TEST_LAUNCHER);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

// The launcher as shell words to put in front of a program in a std::system command line.
inline std::string shell_launcher_prefix() {
  std::string prefix;
  for (const auto& word : launcher_words()) prefix += "'" + word + "' ";
  return prefix;
}

// argv for posix_spawnp: the launcher's words, then the program and its arguments.
inline std::vector<std::string> launched_argv(const std::vector<std::string>& program_and_arguments) {
  std::vector<std::string> argv = launcher_words();
  argv.insert(argv.end(), program_and_arguments.begin(), program_and_arguments.end());
  return argv;
}

}  // namespace driftless::test
