#include "yaml_input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>
#include <vector>

#include "teamtree/task/diagnostic.hpp"
#include "teamtree/task/limits.hpp"
#include "yaml_nesting.hpp"

namespace teamtree::task::detail {

namespace {

std::optional<std::string> not_regular(mode_t mode) {
  if (S_ISREG(mode)) return std::nullopt;
  if (S_ISDIR(mode)) return std::string("it is a directory, not a file");
  const char* what = S_ISCHR(mode)    ? "a character device"
                     : S_ISBLK(mode)  ? "a block device"
                     : S_ISFIFO(mode) ? "a FIFO"
                     : S_ISSOCK(mode) ? "a socket"
                                      : "no regular file";
  return std::string("it is ") + what + ", not a regular file";
}

// Closes the descriptor however reading ends.
struct fd_closer {
  int fd;
  ~fd_closer() {
    if (fd >= 0) ::close(fd);
  }
};

[[noreturn]] void fail(const std::string& file, source_pos at, std::string msg) {
  throw task_error(diagnostic{severity::error, file, at.line, at.col, std::move(msg)});
}

}  // namespace

std::optional<std::string> read_regular_file(const std::string& path, std::string& text) {
  // stat() first: opening a FIFO would wait for a writer, and some devices act on open.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::string(std::strerror(errno));
  if (auto why = not_regular(st.st_mode)) return why;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::string(std::strerror(errno));
  fd_closer closer{fd};
  // The file may have been replaced since stat(): ask the open descriptor again.
  if (::fstat(fd, &st) != 0) return std::string(std::strerror(errno));
  if (auto why = not_regular(st.st_mode)) return why;
  // One byte past the limit is enough to tell that a file is too long, whatever its size
  // says (files in /proc claim 0 bytes; a file may grow while it is read).
  const size_t want = limits::max_file_bytes + 1;
  text.assign(std::min(want, static_cast<size_t>(std::max<off_t>(st.st_size, 0)) + 1), '\0');
  size_t got = 0;
  while (got < want) {
    if (got == text.size()) text.resize(std::min(want, text.size() * 2));
    ssize_t n = ::read(fd, &text[got], text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::string(std::strerror(errno));
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  text.resize(got);
  return std::nullopt;
}

std::string read_input_file(const std::string& path) {
  std::string text;
  if (auto why = read_regular_file(path, text)) fail(path, {0, 0}, "cannot open file: " + *why);
  check_input_size(text, path);
  return text;
}

void check_input_size(std::string_view text, const std::string& file, const std::string& what) {
  if (text.size() <= limits::max_file_bytes) return;
  // Name the place where the limit falls, so that an editor shows how much fits.
  source_pos at{1, 1};
  for (size_t i = 0; i < limits::max_file_bytes; ++i) {
    if (text[i] == '\n') {
      ++at.line;
      at.col = 1;
    } else {
      ++at.col;
    }
  }
  fail(file, at,
       what + " larger than " + std::to_string(limits::max_file_bytes) + " bytes (1 MiB, the limit)");
}

namespace {

// Walks the document as the readers will, aliases spelled out, and stops at the limit: a
// few bytes of `&a [*a, *a]` would otherwise make every reader walk for ever.
void check_expansion(const YAML::Node& root, size_t text_bytes, const std::string& file) {
  const size_t limit =
      std::min(limits::max_expanded_yaml, limits::max_expansion_per_byte * std::max<size_t>(text_bytes, 64));
  size_t nodes = 0, bytes = 0;
  auto visit = [&](const YAML::Node& n) {
    ++nodes;
    if (n.IsScalar()) bytes += n.Scalar().size();
    if (nodes > limit || bytes > limit) {
      const auto m = n.Mark();
      fail(file, {m.line + 1, m.column + 1},
           "aliases expand the document past " + std::to_string(limit) +
               (nodes > limit ? " nodes" : " bytes of scalars") +
               " (the limit: " + std::to_string(limits::max_expansion_per_byte) + " a byte of the file, " +
               std::to_string(limits::max_expanded_yaml) + " in all)");
    }
    return n.IsSequence() || n.IsMap();  // whether it has children to walk
  };
  std::vector<YAML::Node> todo;
  if (visit(root)) todo.push_back(root);
  while (!todo.empty()) {
    YAML::Node n = std::move(todo.back());
    todo.pop_back();
    // Scalars are counted where they are met; only collections wait on the stack.
    if (n.IsSequence()) {
      for (const auto& c : n)
        if (visit(c)) todo.push_back(c);
    } else {
      for (const auto& kv : n) {
        if (visit(kv.first)) todo.push_back(kv.first);
        if (visit(kv.second)) todo.push_back(kv.second);
      }
    }
  }
}

}  // namespace

YAML::Node load_yaml_text(const std::string& text, const std::string& file) {
  check_input_size(text, file);
  if (auto at = yaml_nesting_beyond(text, limits::max_yaml_depth))
    fail(file, *at,
         "YAML nesting deeper than " + std::to_string(limits::max_yaml_depth) + " levels (the limit)");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // The pre-scan let through what yaml-cpp's own guard refused: name our limit all the same.
    fail(file, {e.mark.line + 1, e.mark.column + 1},
         "YAML nesting deeper than " + std::to_string(limits::max_yaml_depth) + " levels (the limit)");
  } catch (const YAML::ParserException& e) {
    // yaml-cpp's message may quote the input's bytes.
    fail(file, {e.mark.line + 1, e.mark.column + 1}, "malformed YAML: " + printable(e.msg, 200));
  }
  // Without a '*' there is no alias, and nothing to spell out.
  if (text.find('*') != std::string::npos) check_expansion(root, text.size(), file);
  return root;
}

}  // namespace teamtree::task::detail
