#pragma once
// A scratch directory for a fake /sys tree, removed with the object.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace driftless::test {

class TempTree {
 public:
  TempTree() {
    std::string pattern = (std::filesystem::temp_directory_path() / "driftless-hw-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    root_ = pattern;
  }
  ~TempTree() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  TempTree(const TempTree&) = delete;
  TempTree& operator=(const TempTree&) = delete;

  const std::string& root() const { return root_; }
  std::filesystem::path path(const std::string& relative) const { return std::filesystem::path(root_) / relative; }

  void write(const std::string& relative, const std::string& text) const {
    std::filesystem::create_directories(path(relative).parent_path());
    std::ofstream(path(relative)) << text;
  }
  std::string read(const std::string& relative) const {
    std::ifstream in(path(relative));
    std::string s;
    std::getline(in, s);
    return s;
  }
  void mkdir(const std::string& relative) const { std::filesystem::create_directories(path(relative)); }

 private:
  std::string root_;
};

}  // namespace driftless::test
