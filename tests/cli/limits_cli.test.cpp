// The `teamtree` binary on hostile input (check, dot and run): every file is refused with
// exit code 2, a short output and the limit it broke — never a crash, a hang or a flood.
// The files are made here, in a temporary directory.

#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "../cli_runner.hpp"
#include "../test_support.hpp"

using teamtree::testing::cli_result;
using teamtree::testing::run_cli;
using teamtree::testing::temp_dir;

namespace {

std::string repeat(const std::string& s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

struct hostile {
  std::string name;  // the file, in the temp dir
  std::string text;
  std::string expect;  // what stderr must say (the limit)
};

std::vector<hostile> hostile_files() {
  std::string long_name;
  for (int i = 0; i < 150; ++i) long_name += "aé";  // 300 characters
  const std::string deeper = "nesting deeper than 200 levels (the limit)";
  return {
      {"deep_infix.yaml", "task: t\ntree: \"" + repeat("(", 10000) + "a" + repeat(")", 10000) + "\"\n",
       deeper},
      {"deep_prefix.yaml",
       "task: t\ntree: \"" + repeat("(THEN a ", 10000) + "b" + repeat(")", 10000) + "\"\n", deeper},
      {"deep_while.yaml",
       "task: t\ntree: \"" + repeat("(a WHILE ", 10000) + "b" + repeat(")", 10000) + "\"\n", deeper},
      {"deep_nested.yaml",
       "task: t\ntree: " + repeat("{then: [a, ", 10000) + "b" + repeat("]}", 10000) + "\n",
       "YAML nesting deeper than 450 levels (the limit)"},
      {"deep_nested_block.yaml",
       [] {
         std::string s = "task: t\ntree:\n";
         for (size_t i = 0; i < 400; ++i) {
           const std::string ind(2 + 2 * i, ' ');
           s += ind + "then:\n" + ind + "- a\n" + ind + "-\n";
         }
         return s + std::string(2 + 2 * 400, ' ') + "b\n";
       }(),
       "YAML nesting deeper than 450 levels (the limit)"},
      {"zero_task.yaml", "scenario: s\ntask: /dev/zero\nrobots: [{id: r1}]\n",
       "zero_task.yaml:2:7: error: cannot open the task file '/dev/zero': it is a character device, not a "
       "regular file"},
      {"big.yaml", "task: t\ntree: a THEN b\n#" + std::string(2 << 20, 'x') + "\n",
       "error: file larger than 1048576 bytes (1 MiB, the limit)"},
      {"bad_list.yaml",
       "task: t\ntree: a\nbehaviors:\n  a: {capabilities: [" + repeat("1, ", 100000) + "]}\n",
       "bad_list.yaml:4:30022: error: more than 10000 entries in 'capabilities' of behavior 'a' (the limit)"},
      {"long_name.yaml", "task: t\ntree: a THEN " + long_name + "\n",
       "long_name.yaml:2:14: error: name longer than 256 characters (the limit): '" + repeat("aé", 32) +
           "…'"},
      {"many_robots.yaml",
       "scenario: s\ntask: {task: t, tree: a}\nrobots:\n" + repeat("  - {id: r}\n", 10001),
       "many_robots.yaml:10004:5: error: more than 10000 robots in 'robots' (the limit)"},
      {"many_errors.yaml",
       [] {
         std::string s = "task: t\ntree: b0\nbehaviors:\n";
         for (int i = 0; i < 5000; ++i) s += "  b" + std::to_string(i) + ": {duration: x}\n";
         return s;
       }(),
       "many_errors.yaml:104:20: error: … and 4900 more errors (the limit is 100 errors)"},
      {"alias_bomb.yaml", "task: t\ntree: &x {then: [a, *x, *x]}\n", "aliases expand the document past"},
  };
}

}  // namespace

TEST_CASE("cli/check, dot and run refuse hostile files with exit 2, a short output and the limit named",
          "[cli][limits]") {
  temp_dir dir;
  for (const auto& h : hostile_files()) {
    const std::string path = dir.write(h.name, h.text);
    for (const char* command : {"check", "dot", "run"}) {
      INFO(command << " " << h.name);
      cli_result r = run_cli({command, path});
      INFO(r.err.substr(0, 2000));
      CHECK(r.code == 2);  // not a signal (128 + n), not a pass
      CHECK(r.out.size() + r.err.size() < 64 * 1024);
      CHECK_THAT(r.err, Catch::Contains(h.expect));
      CHECK(r.out.empty());
    }
  }
}

TEST_CASE("cli/check and dot refuse a device, a directory and a FIFO given as the file", "[cli][limits]") {
  temp_dir dir;
  const std::string fifo = (dir.path() / "fifo").string();
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const std::vector<std::pair<std::string, std::string>> files{
      {"/dev/zero", "/dev/zero: error: cannot open file: it is a character device, not a regular file"},
      {dir.path().string(), dir.path().string() + ": error: cannot open file: it is a directory, not a file"},
      {fifo, fifo + ": error: cannot open file: it is a FIFO, not a regular file"},
  };
  for (const auto& [file, message] : files)
    for (const char* command : {"check", "dot", "run"}) {
      INFO(command << " " << file);
      cli_result r = run_cli({command, file});
      CHECK(r.code == 2);
      CHECK(r.err == message + "\n");
    }
}

TEST_CASE("cli/check --expr refuses a deep expression with its position", "[cli][limits]") {
  cli_result r = run_cli({"check", "--expr", repeat("(a OR ", 5000) + "b" + repeat(")", 5000)});
  CHECK(r.code == 2);
  CHECK(r.err == "<expr>:1:1201: error: nesting deeper than 200 levels (the limit)\n");
}
