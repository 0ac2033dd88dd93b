#pragma once
// Small helpers shared by the test files: where the test data lives, a temporary directory
// that removes itself, reading and writing whole files.

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace teamtree::testing {

namespace fs = std::filesystem;

inline fs::path source_dir() {
  return fs::path(TEAMTREE_SOURCE_DIR);
}
inline fs::path data_dir() {
  return source_dir() / "tests" / "data";
}
inline std::string data_file(const std::string& rel) {
  return (data_dir() / rel).string();
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + p.string());
  out << text;
}

/// A fresh directory under the system temp dir, removed with everything in it at scope exit.
class temp_dir {
 public:
  temp_dir() {
    std::string tmpl = (fs::temp_directory_path() / "teamtree-test-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~temp_dir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  temp_dir(const temp_dir&) = delete;
  temp_dir& operator=(const temp_dir&) = delete;

  const fs::path& path() const { return path_; }
  /// Writes `text` to `name` inside the directory; returns the full path.
  std::string write(const std::string& name, const std::string& text) const {
    fs::path p = path_ / name;
    write_text(p, text);
    return p.string();
  }

 private:
  fs::path path_;
};

}  // namespace teamtree::testing
