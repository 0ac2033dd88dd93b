// The input limits of limits.hpp: each is an error with file:line:col that names the limit,
// never a crash, a hang or a flood; the largest legal inputs still load, print and measure.

#include "teamtree/task/limits.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <functional>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "teamtree/task/bounds.hpp"
#include "teamtree/task/dot.hpp"
#include "teamtree/task/fingerprint.hpp"
#include "teamtree/task/loader.hpp"
#include "teamtree/task/parser.hpp"
#include "teamtree/task/printer.hpp"
#include "teamtree/task/task_tree.hpp"
#include "teamtree/task/validate.hpp"

using namespace teamtree::task;
using teamtree::testing::temp_dir;

namespace {

// The error `load` raises; fails the test when it raises none.
task_error error_of(const std::function<void()>& load) {
  try {
    load();
  } catch (const task_error& e) {
    return e;
  }
  FAIL("expected a task_error");
  throw;  // unreachable
}

// The one error a text gives as a task file.
diagnostic task_text_error(const std::string& text, const std::string& file = "t.yaml") {
  auto e = error_of([&] { (void)load_task_text(text, file); });
  REQUIRE(e.diagnostics().size() == 1);
  return e.diagnostics()[0];
}

// 1-based line and column of a byte offset.
source_pos pos_at(const std::string& text, size_t offset) {
  source_pos p{1, 1};
  for (size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.col = 1;
    } else {
      ++p.col;
    }
  }
  return p;
}

// Offset of the n-th (1-based) occurrence of `needle`.
size_t nth(const std::string& text, const std::string& needle, size_t n) {
  size_t at = std::string::npos;
  for (size_t k = 0, from = 0; k < n && (k == 0 || at != std::string::npos); ++k, from = at + 1)
    at = text.find(needle, from);
  REQUIRE(at != std::string::npos);
  return at;
}

std::string repeat(const std::string& s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

void check_at(const diagnostic& d, const std::string& file, source_pos p, const std::string& message) {
  CHECK(d.file == file);
  CHECK(d.line == p.line);
  CHECK(d.col == p.col);
  CHECK(d.message == message);
}

// True when every byte sequence of s is well-formed UTF-8.
bool valid_utf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return false;
    i += n;
  }
  return true;
}

const std::string deeper = "nesting deeper than 200 levels (the limit)";
const std::string too_many_nodes = "more than 100000 nodes (the limit)";

// A THEN chain nested `levels` deep in prefix form: (THEN a (THEN a ... (THEN a b)...)).
std::string prefix_chain(size_t levels) {
  return repeat("(THEN a ", levels) + "b" + repeat(")", levels);
}

// The same as nested YAML maps in flow style: {then: [a, {then: [a, ... b]}]}.
std::string nested_chain(size_t levels) {
  return repeat("{then: [a, ", levels) + "b" + repeat("]}", levels);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Nesting

TEST_CASE("limits/parentheses nested past the limit are an error at the '(' that passes it", "[limits]") {
  const std::string ok = repeat("(", 200) + "a" + repeat(")", 200);
  CHECK(parse_expression(ok).name == "a");
  const std::string text = repeat("(", 10000) + "a" + repeat(")", 10000);
  auto e = error_of([&] { (void)parse_expression(text, text_origin{"t.yaml", 3, 7}); });
  REQUIRE(e.diagnostics().size() == 1);
  check_at(e.diagnostics()[0], "t.yaml", {3, 7 + 200}, deeper);
}

TEST_CASE("limits/a prefix tree nested past the limit is an error at its 201st group", "[limits]") {
  const std::string text = prefix_chain(10000);
  auto e = error_of([&] { (void)parse_expression(text); });
  REQUIRE(e.diagnostics().size() == 1);
  check_at(e.diagnostics()[0], "", pos_at(text, nth(text, "(", 201)), deeper);
}

TEST_CASE("limits/nested WHILEs past the limit are an error", "[limits]") {
  const std::string text = repeat("(a WHILE ", 10000) + "b" + repeat(")", 10000);
  auto e = error_of([&] { (void)task_from_expression(text); });
  check_at(e.diagnostics().at(0), "<expr>", pos_at(text, nth(text, "(", 201)), deeper);
}

TEST_CASE("limits/a tree of 200 levels is legal, of 201 levels an error at its deepest node", "[limits]") {
  // 199 THENs: their leaves are level 200.
  task_spec ok = task_from_expression(prefix_chain(199));
  CHECK(validate(ok, nullptr).empty());
  CHECK(task_tree::build(ok).nodes().back().depth == 199);
  // 200 prefix groups parse (200 levels of parentheses) but make a tree of 201 levels.
  const std::string text = prefix_chain(200);
  task_spec deep = task_from_expression(text);
  auto diags = validate(deep, nullptr);
  REQUIRE(diags.size() == 1);
  // Pre-order: the first node at level 201 is the first child of the 200th THEN.
  check_at(diags[0], "", pos_at(text, nth(text, "(THEN a", 200) + 6), deeper);
}

TEST_CASE("limits/a nested YAML tree past the limit is an error at its first node too deep", "[limits]") {
  const std::string ok = "task: t\ntree: " + nested_chain(199) + "\n";
  task_spec t = load_task_text(ok, "t.yaml");
  CHECK(task_tree::build(t).size() == 199 * 2 + 1);

  const std::string text = "task: t\ntree: " + nested_chain(200) + "\n";
  // The leaves of the 200th map are level 201.
  check_at(task_text_error(text), "t.yaml", pos_at(text, nth(text, "{then: [a", 200) + 8), deeper);
}

TEST_CASE("limits/an expression inside a nested YAML tree counts towards the same depth", "[limits]") {
  // 150 maps, then an expression of 60 levels inside the 150th.
  const std::string text = "task: t\ntree: " + repeat("{then: [a, ", 150) + "'" + prefix_chain(60) + "'" +
                           repeat("]}", 150) + "\n";
  // Maps are levels 1-150, the expression's groups 151 on: the 50th group's children are 201.
  check_at(task_text_error(text), "t.yaml", pos_at(text, nth(text, "(THEN a", 50) + 6), deeper);
}

TEST_CASE("limits/YAML nested past its limit is refused before yaml-cpp parses it", "[limits]") {
  const std::string yaml_deeper = "YAML nesting deeper than 450 levels (the limit)";
  // Flow: the root map is one level, every '[' one more, the innermost scalar one more.
  const std::string flow = "task: t\ntree: " + repeat("[", 10000) + "a" + repeat("]", 10000) + "\n";
  check_at(task_text_error(flow), "t.yaml", pos_at(flow, nth(flow, "[", 449)), yaml_deeper);
  // Block: "- - - a" nests one sequence an item.
  const std::string block = "task: t\ntree:\n" + repeat("- ", 10000) + "a\n";
  check_at(task_text_error(block), "t.yaml", pos_at(block, nth(block, "- ", 449)), yaml_deeper);
  // Block maps, one level a line.
  std::string maps = "task: t\n";
  for (int i = 0; i < 600; ++i) maps += std::string(static_cast<size_t>(i), ' ') + "k:\n";
  check_at(task_text_error(maps), "t.yaml", {451, 450}, yaml_deeper);
  // Just under the limit it is yaml-cpp's to read: no nesting error.
  const std::string fits = "task: t\ntree: " + repeat("[", 448) + "a" + repeat("]", 448) + "\n";
  CHECK_THAT(task_text_error(fits).message, !Catch::Contains("nesting"));
}

TEST_CASE("limits/a nested YAML tree of the deepest legal depth passes the YAML pre-scan in every layout",
          "[limits]") {
  // Indented and non-indented block sequences, in a scenario (one more YAML level).
  std::string indented = "scenario: s\nrobots: [{id: r1}]\ntask:\n  task: t\n  tree:\n";
  std::string compact = indented;
  for (size_t i = 0; i < 199; ++i) {
    std::string ind(4 + 4 * i, ' ');
    indented += ind + "then:\n" + ind + "  - a\n" + ind + "  -\n";
    std::string cind(4 + 2 * i, ' ');
    compact += cind + "then:\n" + cind + "- a\n" + cind + "-\n";
  }
  indented += std::string(4 + 4 * 199, ' ') + "b\n";
  compact += std::string(4 + 2 * 199, ' ') + "b\n";
  for (const auto& text : {indented, compact}) {
    scenario_spec s = load_scenario_text(text, "s.yaml");
    CHECK(task_tree::build(s.task).size() == 199 * 2 + 1);
  }
}

// ---------------------------------------------------------------------------------------------
// Size

TEST_CASE("limits/an expression of more than 100000 nodes is an error at the node past the limit",
          "[limits]") {
  // 99,999 leaves and their THEN: 100,000 nodes.
  const std::string ok = repeat("a THEN ", 99998) + "b";
  CHECK(parse_expression(ok).children.size() == 99999);
  // The THEN counts when its first operator is seen: leaf k is node k + 1.
  const std::string text = repeat("a THEN ", 100000) + "b";
  auto e = error_of([&] { (void)parse_expression(text, text_origin{"t.yaml", 1, 1}); });
  check_at(e.diagnostics().at(0), "t.yaml", pos_at(text, 7 * 99999), too_many_nodes);
}

TEST_CASE("limits/a nested YAML tree of more than 100000 nodes is an error at the node past the limit",
          "[limits]") {
  const std::string text = "task: t\ntree: {then: [" + repeat("a, ", 100000) + "b]}\n";
  check_at(task_text_error(text), "t.yaml", pos_at(text, nth(text, "a, ", 100000)), too_many_nodes);
  // Over several roots: the root that passes the limit.
  const std::string roots =
      "task: t\ntree:\n  - " + repeat("a AND ", 60000) + "b\n  - " + repeat("a AND ", 60000) + "b\n";
  check_at(task_text_error(roots), "t.yaml", {4, 5}, too_many_nodes);
}

// THEN(a, THEN(a, ... THEN(a, x))), `levels` deep, built without recursion.
expr code_chain(int levels) {
  expr root = expr::leaf("x");
  for (int i = 0; i < levels; ++i) {
    expr g = expr::goal(node_kind::then_node, {});
    g.children.push_back(expr::leaf("a"));
    g.children.push_back(std::move(root));
    root = std::move(g);
  }
  return root;
}

// An expr is destroyed recursively: unwrap a deep one level by level.
void unwrap(expr& e) {
  while (!e.children.empty()) {
    expr inner = std::move(e.children.back());
    e = std::move(inner);
  }
}

TEST_CASE("limits/a tree built in code past the limits is refused by validate, not walked", "[limits]") {
  // Far deeper than anything the parser makes: checking, printing, comparing and giving
  // defaults do not recurse.
  task_spec t;
  t.roots.push_back(code_chain(100000));
  auto diags = validate(t, nullptr);
  REQUIRE(diags.size() == 1);
  check_at(diags[0], "", {1, 1}, deeper);
  const std::string prefix = to_prefix(t.roots[0]);
  CHECK(prefix.size() == 100000 * 9 + 1);
  CHECK(prefix.compare(0, 16, "(THEN a (THEN a ") == 0);
  CHECK(to_infix(t.roots[0]).size() == 100000 * 9 - 1);
  CHECK(same_tree(t.roots[0], t.roots[0]));
  add_default_behaviors(t);
  CHECK(t.behaviors.size() == 2);
  unwrap(t.roots[0]);

  // Flattening and measuring neither (ids grow with depth: a shallower chain).
  task_spec s;
  s.roots.push_back(code_chain(3000));
  add_default_behaviors(s);
  task_tree tree = task_tree::build(s);
  CHECK(tree.size() == 6001);
  CHECK(tree.nodes().back().depth == 3000);
  CHECK(lower_bound(tree, 1) == 3001);
  CHECK(urgency(tree, 1, measure_all(tree)) == 3001);
  CHECK(to_dot(tree).size() > 6001);
  unwrap(s.roots[0]);
}

TEST_CASE("limits/a file larger than 1 MiB is an error at the place where the limit falls", "[limits]") {
  temp_dir dir;
  // A valid task padded with a comment: 1 MiB exactly loads.
  std::string head = "task: t\ntree: a THEN b\n#";
  std::string exact = head + std::string(limits::max_file_bytes - head.size(), 'x');
  CHECK(load_task_file(dir.write("exact.yaml", exact)).roots.size() == 1);
  std::string big = head + std::string(2 * limits::max_file_bytes, 'x');
  const std::string path = dir.write("big.yaml", big);
  auto e = error_of([&] { (void)load_task_file(path); });
  REQUIRE(e.diagnostics().size() == 1);
  check_at(e.diagnostics()[0], path, pos_at(big, limits::max_file_bytes),
           "file larger than 1048576 bytes (1 MiB, the limit)");
  // The same for text, and for a scenario.
  check_at(task_text_error(big, "t.yaml"), "t.yaml", pos_at(big, limits::max_file_bytes),
           "file larger than 1048576 bytes (1 MiB, the limit)");
  CHECK_THROWS_AS(load_scenario_file(path), task_error);
  CHECK_THROWS_AS(is_scenario_file(path), task_error);
  // An expression too.
  auto x = error_of([&] { (void)task_from_expression(std::string(limits::max_file_bytes + 1, 'a')); });
  check_at(x.diagnostics().at(0), "<expr>", {1, 1048577},
           "expression larger than 1048576 bytes (1 MiB, the limit)");
}

// ---------------------------------------------------------------------------------------------
// Files that are not files

TEST_CASE("limits/only regular files are read: a device, a directory, a FIFO, a missing file", "[limits]") {
  temp_dir dir;
  auto single = [](const std::string& path) {
    auto e = error_of([&] { (void)load_task_file(path); });
    REQUIRE(e.diagnostics().size() == 1);
    CHECK(e.diagnostics()[0].file == path);
    CHECK(e.diagnostics()[0].line == 0);
    return e.diagnostics()[0].message;
  };
  CHECK(single("/dev/zero") == "cannot open file: it is a character device, not a regular file");
  CHECK(single(dir.path().string()) == "cannot open file: it is a directory, not a file");
  const std::string fifo = (dir.path() / "fifo").string();
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(single(fifo) == "cannot open file: it is a FIFO, not a regular file");  // and does not block
  CHECK(single((dir.path() / "none.yaml").string()) == "cannot open file: No such file or directory");
  const std::string locked = dir.write("locked.yaml", "task: t\ntree: a\n");
  REQUIRE(chmod(locked.c_str(), 0) == 0);
  if (access(locked.c_str(), R_OK) != 0)  // root reads anything
    CHECK(single(locked) == "cannot open file: Permission denied");
  for (const std::string& p : {std::string("/dev/zero"), fifo, dir.path().string()}) {
    CHECK_THROWS_AS(is_scenario_file(p), task_error);
    CHECK_THROWS_AS(load_scenario_file(p), task_error);
  }
}

TEST_CASE("limits/a scenario's task path gets the same checks, reported at 'task:'", "[limits]") {
  temp_dir dir;
  const std::string fifo = (dir.path() / "fifo").string();
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  dir.write("big.yaml", "task: t\ntree: a\n#" + std::string(limits::max_file_bytes, 'x'));
  struct probe {
    std::string task;
    std::string message;
  };
  const std::vector<probe> probes{
      {"/dev/zero", "cannot open the task file '/dev/zero': it is a character device, not a regular file"},
      {"fifo", "cannot open the task file '" + fifo + "': it is a FIFO, not a regular file"},
      {".", "cannot open the task file '" + dir.path().string() + "/.': it is a directory, not a file"},
      {"none.yaml",
       "cannot open the task file '" + dir.path().string() + "/none.yaml': No such file or directory"},
  };
  for (const auto& p : probes) {
    INFO(p.task);
    const std::string path = dir.write("s.yaml", "scenario: s\ntask: " + p.task + "\nrobots: [{id: r1}]\n");
    auto e = error_of([&] { (void)load_scenario_file(path); });
    REQUIRE(e.diagnostics().size() == 1);
    check_at(e.diagnostics()[0], path, {2, 7}, p.message);
  }
  const std::string path = dir.write("s.yaml", "scenario: s\ntask: big.yaml\nrobots: [{id: r1}]\n");
  auto e = error_of([&] { (void)load_scenario_file(path); });
  REQUIRE(e.diagnostics().size() == 1);
  CHECK(e.diagnostics()[0].file == dir.path().string() + "/big.yaml");
  CHECK(e.diagnostics()[0].message == "file larger than 1048576 bytes (1 MiB, the limit)");
}

// ---------------------------------------------------------------------------------------------
// Names

TEST_CASE("limits/a name longer than 256 characters is an error that shows it shortened", "[limits]") {
  const std::string ok(256, 'n');
  CHECK(parse_expression(ok + " THEN b").children[0].name == ok);
  const std::string text = "a THEN " + std::string(300, 'n');
  auto e = error_of([&] { (void)parse_expression(text); });
  check_at(e.diagnostics().at(0), "", {1, 8},
           "name longer than 256 characters (the limit): '" + std::string(64, 'n') + "…'");
}

TEST_CASE("limits/a long name with non-ASCII characters names the limit and is cut between characters",
          "[limits]") {
  // 300 characters, 2 bytes each: the word's length is checked before its characters.
  std::string word;
  for (int i = 0; i < 150; ++i) word += "aé";
  const std::string shown = "'" + word.substr(0, 96) + "…'";  // 64 characters: 32 × "aé"
  auto e = error_of([&] { (void)parse_expression("x AND " + word); });
  check_at(e.diagnostics().at(0), "", {1, 7}, "name longer than 256 characters (the limit): " + shown);
  CHECK(valid_utf8(e.diagnostics()[0].message));

  const std::string behavior = "task: t\ntree: a\nbehaviors:\n  " + word + ": {duration: 1}\n";
  check_at(task_text_error(behavior), "t.yaml", {4, 3},
           "behavior name is longer than 256 characters (the limit): " + shown);
  const std::string robot = "scenario: s\ntask: {task: t, tree: a}\nrobots: [{id: " + word + "}]\n";
  auto r = error_of([&] { (void)load_scenario_text(robot, "s.yaml"); });
  check_at(r.diagnostics().at(0), "s.yaml", {3, 15},
           "'id' of robot 1 is longer than 256 characters (the limit): " + shown);
  const std::string cap = "task: t\ntree: a\nbehaviors:\n  a: {capabilities: [" + word + "]}\n";
  check_at(task_text_error(cap), "t.yaml", {4, 22},
           "a name in 'capabilities' of behavior 'a' is longer than 256 characters (the limit): " + shown);
}

TEST_CASE("limits/a character that is not allowed is shown whole, however many bytes it has", "[limits]") {
  auto e = error_of([&] { (void)parse_expression("a THEN bé"); });
  check_at(e.diagnostics().at(0), "", {1, 9},
           "unexpected character 'é': expected a behavior name, an operator, '(' or ')'");
  auto emoji = error_of([&] { (void)parse_expression("\xf0\x9f\xa4\x96 OR b"); });
  CHECK(emoji.diagnostics().at(0).message ==
        "unexpected character '\xf0\x9f\xa4\x96': expected a behavior name, an operator, '(' or ')'");
  // A byte that starts no character, and a control character, are written as escapes.
  auto stray = error_of([&] { (void)parse_expression("a\x80"); });
  CHECK(stray.diagnostics().at(0).message ==
        "unexpected character '\\x80': expected a behavior name, an operator, '(' or ')'");
  auto bell = error_of([&] { (void)parse_expression("a\x07"); });
  CHECK(bell.diagnostics().at(0).message ==
        "unexpected character '\\x07': expected a behavior name, an operator, '(' or ')'");
}

TEST_CASE("limits/quote shortens between UTF-8 characters and escapes what is not printable", "[limits]") {
  CHECK(quote("abc") == "'abc'");
  CHECK(quote(std::string(64, 'x')) == "'" + std::string(64, 'x') + "'");
  CHECK(quote(std::string(65, 'x')) == "'" + std::string(64, 'x') + "…'");
  std::string euros;
  for (int i = 0; i < 70; ++i) euros += "€";
  std::string q = quote(euros);
  CHECK(q == "'" + euros.substr(0, 64 * 3) + "…'");
  CHECK(valid_utf8(q));
  CHECK(quote("a\nb\tc\x01") == "'a\\nb\\tc\\x01'");
  CHECK(quote("\xe2\x82") == "'\\xe2\\x82'");           // a truncated sequence
  CHECK(quote("\xed\xa0\x80") == "'\\xed\\xa0\\x80'");  // a surrogate
  CHECK(quote("abcdef", 3) == "'abc…'");
  CHECK(utf8_length("a€b") == 3);
}

// ---------------------------------------------------------------------------------------------
// Counts

TEST_CASE("limits/a team of more than 10000 robots is an error at the robot past the limit", "[limits]") {
  std::string text = "scenario: s\ntask: {task: t, tree: a}\nrobots:\n";
  for (int i = 0; i < 10000; ++i) text += "  - {id: r" + std::to_string(i) + "}\n";
  CHECK(load_scenario_text(text, "s.yaml").robots.size() == 10000);
  text += "  - {id: extra}\n";
  auto e = error_of([&] { (void)load_scenario_text(text, "s.yaml"); });
  REQUIRE(e.diagnostics().size() == 1);
  check_at(e.diagnostics()[0], "s.yaml", {4 + 10000, 5}, "more than 10000 robots in 'robots' (the limit)");
}

TEST_CASE("limits/a list of more than 10000 entries is an error at the entry past the limit", "[limits]") {
  const std::string head = "task: t\ntree: a\nbehaviors:\n  a: {capabilities: [";
  std::string caps;
  for (int i = 0; i < 10000; ++i) caps += "c" + std::to_string(i) + ", ";
  CHECK(load_task_text(head + caps + "]}\n", "t.yaml").behaviors.at("a").capabilities.size() == 10000);
  const std::string text = head + caps + "over, 1, 2]}\n";
  check_at(task_text_error(text), "t.yaml", pos_at(text, text.find("over")),
           "more than 10000 entries in 'capabilities' of behavior 'a' (the limit)");
  // 100,000 bad elements: one error, not one an element.
  const std::string bad = head + repeat("1, ", 100000) + "]}\n";
  check_at(task_text_error(bad), "t.yaml", pos_at(bad, head.size() + 3 * 10000),
           "more than 10000 entries in 'capabilities' of behavior 'a' (the limit)");
  // Maps: world predicates.
  std::string preds = "scenario: s\ntask: {task: t, tree: a}\nrobots: [{id: r}]\nworld:\n  predicates:\n";
  for (int i = 0; i <= 10000; ++i) preds += "    p" + std::to_string(i) + ": true\n";
  auto p = error_of([&] { (void)load_scenario_text(preds, "s.yaml"); });
  check_at(p.diagnostics().at(0), "s.yaml", {6 + 10000, 5},
           "more than 10000 entries in 'world.predicates' (the limit)");
}

TEST_CASE("limits/after 100 errors the rest are counted in one line at the first left out", "[limits]") {
  std::string text = "task: t\ntree: b0\nbehaviors:\n";
  for (int i = 0; i < 150; ++i) text += "  b" + std::to_string(i) + ": {duration: x}\n";
  auto e = error_of([&] { (void)load_task_text(text, "t.yaml"); });
  REQUIRE(e.diagnostics().size() == 101);
  for (size_t i = 0; i < 100; ++i) CHECK(e.diagnostics()[i].line == 4 + static_cast<int>(i));
  check_at(e.diagnostics()[100], "t.yaml", {104, 20}, "… and 50 more errors (the limit is 100 errors)");
  CHECK(e.diagnostics()[100].omitted == 50);
  const std::string what = e.what();
  CHECK(std::count(what.begin(), what.end(), '\n') == 100);

  // Warnings too: 150 behaviors described and never used.
  std::string unused = "task: t\ntree: a\nbehaviors:\n";
  for (int i = 0; i < 150; ++i) unused += "  u" + std::to_string(i) + ": {}\n";
  task_spec t = load_task_text(unused, "t.yaml");
  REQUIRE(t.warnings.size() == 101);
  CHECK(t.warnings[100].message == "… and 50 more warnings (the limit is 100 warnings)");
}

TEST_CASE("limits/add_diagnostic keeps 100 of each severity and merges summaries", "[limits]") {
  std::vector<diagnostic> list;
  for (int i = 0; i < 250; ++i) add_diagnostic(list, {severity::error, "f", i + 1, 1, "e"});
  for (int i = 0; i < 3; ++i) add_diagnostic(list, {severity::warning, "f", i + 1, 1, "w"});
  REQUIRE(list.size() == 104);
  CHECK(list[100].omitted == 150);
  CHECK(list[100].line == 101);
  std::vector<diagnostic> merged;
  add_diagnostic(merged, {severity::error, "g", 1, 1, "first"});
  for (const auto& d : list) add_diagnostic(merged, d);
  size_t errors = 0, omitted = 0;
  for (const auto& d : merged)
    if (d.level == severity::error) (d.omitted ? omitted : errors) += d.omitted ? d.omitted : 1;
  CHECK(errors == 100);
  CHECK(omitted == 151);
  CHECK(task_error(std::vector<diagnostic>(500, diagnostic{})).diagnostics().size() == 101);
}

TEST_CASE("limits/aliases that spell out more than a file could hold are an error", "[limits]") {
  auto message = [](size_t limit, const char* what = " nodes") {
    return "aliases expand the document past " + std::to_string(limit) + what +
           " (the limit: 16 a byte of the file, 2097152 in all)";
  };
  // A cycle: the nested-tree reader would follow it for ever. Short texts get 16 × 64;
  // "then" again and again passes the limit on bytes first.
  const std::string cycle = "task: t\ntree: &x {then: [a, *x]}\n";
  check_at(task_text_error(cycle), "t.yaml", {2, 11}, message(1024, " bytes of scalars"));
  // Doubling lists: 2^31 names from a few lines.
  std::string laughs = "task: t\ntree: a\nl0: &l0 [a, a]\n";
  for (int i = 1; i <= 30; ++i)
    laughs += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [*l" + std::to_string(i - 1) + ", *l" +
              std::to_string(i - 1) + "]\n";
  laughs += "behaviors:\n  a: {capabilities: *l30}\n";
  CHECK(task_text_error(laughs).message == message(16 * laughs.size()));
  // However long the file, 2 Mi in all.
  const std::string padded = "#" + std::string(200000, 'x') + "\n" + laughs;
  CHECK(task_text_error(padded).message == message(2097152));
  // Ordinary reuse stays legal.
  task_spec t =
      load_task_text("task: t\ntree: a AND b\nbehaviors:\n  a: &d {duration: 3}\n  b: *d\n", "t.yaml");
  CHECK(t.behaviors.at("b").duration == 3);
}

TEST_CASE("limits/task_tree::find walks the id and takes only its exact spelling", "[limits]") {
  task_tree t =
      task_tree::build(task_from_expression("a THEN (b OR c OR d OR e OR f OR g OR h OR i OR j OR k OR l)"));
  CHECK(t.find("0") == 0);
  CHECK(t.at(t.find("0.1.10")).name == "l");
  CHECK(t.find("0.1.11") == -1);
  CHECK(t.find("0.01") == -1);
  CHECK(t.find("0..1") == -1);
  CHECK(t.find("0.") == -1);
  CHECK(t.find("1") == -1);
  CHECK(t.find("0.1.99999999999999999999") == -1);
  for (const auto& n : t.nodes()) CHECK(t.at(t.find(n.id)).id == n.id);
}

// ---------------------------------------------------------------------------------------------
// The largest legal inputs: they complete (timings are in the README, not asserted here).

TEST_CASE("limits/the largest legal inputs load, print, measure and draw", "[limits][large]") {
  // A flat chain of 99,999 behaviors: one n-ary THEN.
  const std::string flat = repeat("a THEN ", 99998) + "b";
  task_spec chain = task_from_expression(flat);
  REQUIRE(chain.roots[0].children.size() == 99999);
  CHECK(validate(chain, nullptr).empty());
  task_tree tree = task_tree::build(chain);
  auto measures = measure_all(tree);
  CHECK(urgency(tree, 1, measures) == 99999);
  CHECK(urgency(tree, static_cast<node_index>(tree.size() - 1), measures) == 1);
  CHECK(lower_bound(tree, 3) == 99999);
  CHECK(same_tree(parse_expression(to_infix(chain.roots[0])), chain.roots[0]));
  CHECK(fingerprint(chain).size() == 16);
  CHECK(to_dot(tree).size() > tree.size() * 20);

  // The deepest legal chain in each form.
  const std::string deep = prefix_chain(199);
  task_spec nested = load_task_text("task: t\ntree: " + nested_chain(199) + "\n", "t.yaml");
  task_spec prefix = load_task_text("task: t\ntree: \"" + deep + "\"\n", "t.yaml");
  CHECK(same_tree(nested.roots[0], prefix.roots[0]));
  CHECK(to_prefix(nested.roots[0]) == deep);
  CHECK(same_tree(parse_expression(to_infix(prefix.roots[0])), prefix.roots[0]));
  task_tree dt = task_tree::build(prefix);
  CHECK(dt.nodes().back().id.size() == 1 + 2 * 199);
  CHECK(lower_bound(dt, 1) == 200);

  // 100,000 nodes 200 levels deep: a chain with a wide THEN at its bottom, nested in YAML.
  std::string wide = "task: t\ntree: " + repeat("{then: [a, ", 198) + "{then: [" + repeat("a, ", 99600) +
                     "b]}" + repeat("]}", 198) + "\n";
  task_spec big = load_task_text(wide, "t.yaml");
  task_tree bt = task_tree::build(big);
  CHECK(bt.size() == 198 * 2 + 1 + 99601);
  CHECK(bt.nodes().back().depth == 199);
  auto bm = measure_all(bt);
  double sum = 0;
  for (size_t i = 0; i < bt.size(); ++i)
    if (bt.nodes()[i].is_leaf()) sum += urgency(bt, static_cast<node_index>(i), bm);
  CHECK(sum > 0);
  CHECK(fingerprint(big).size() == 16);
}

// ---------------------------------------------------------------------------------------------
// What the fuzzers found (tests/fuzz/); each input is also in the fuzzers' corpus.

TEST_CASE("limits/fuzz: a yaml-cpp message that quotes a byte of the input stays valid UTF-8",
          "[limits][fuzz]") {
  // corpus/fuzz_task_loader/regress_yaml_message_bytes: yaml-cpp put the raw byte 0xfc
  // of a bad escape into its message.
  check_at(task_text_error("task: \"\\\xfc\"\n"), "t.yaml", {1, 10},
           "malformed YAML: unknown escape character: \\xfc");
}
