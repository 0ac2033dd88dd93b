// The task language of docs/semantics.md §1: infix and prefix forms, errors with positions, and
// print/parse round trips.

#include "teamtree/task/parser.hpp"

#include <catch2/catch.hpp>
#include <cctype>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "teamtree/task/printer.hpp"

using namespace teamtree::task;

namespace {

// The one diagnostic a bad expression gives; fails the test when the text parses.
diagnostic parse_error(std::string_view text, const text_origin& origin = {}) {
  try {
    (void)parse_expression(text, origin);
  } catch (const task_error& e) {
    REQUIRE(e.diagnostics().size() == 1);
    return e.diagnostics().front();
  }
  FAIL("expected a task_error for: " << text);
  return {};
}

std::string prefix_of(std::string_view text) {
  return to_prefix(parse_expression(text));
}

// Offset of a 1-based (line, col) in text.
size_t offset_of(const std::string& text, source_pos p) {
  size_t off = 0;
  for (int l = 1; l < p.line; ++l) {
    off = text.find('\n', off);
    REQUIRE(off != std::string::npos);
    ++off;
  }
  return off + static_cast<size_t>(p.col - 1);
}

}  // namespace

TEST_CASE("parser/paper example 1 parses to its prefix form", "[parser]") {
  auto e = parse_expression("a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))");
  CHECK(to_prefix(e) == "(THEN a (AND (OR b c) (THEN d e (WHILE f g))))");
}

TEST_CASE("parser/paper example 2 parses to its prefix form, and back from it", "[parser]") {
  const std::string infix = "a THEN ((b THEN c) AND (d OR e OR (f WHILE g)))";
  const std::string prefix = "(THEN a (AND (THEN b c) (OR d e (WHILE f g))))";
  auto from_infix = parse_expression(infix);
  auto from_prefix = parse_expression(prefix);
  CHECK(to_prefix(from_infix) == prefix);
  CHECK(same_tree(from_infix, from_prefix));
  CHECK(to_infix(from_prefix) == infix);
}

TEST_CASE("parser/a chain of one operator is one n-ary node", "[parser]") {
  auto e = parse_expression("d THEN e THEN x");
  REQUIRE(e.kind == node_kind::then_node);
  REQUIRE(e.children.size() == 3);
  CHECK(e.children[0].name == "d");
  CHECK(e.children[1].name == "e");
  CHECK(e.children[2].name == "x");
  CHECK(prefix_of("a OR b OR c OR d OR e") == "(OR a b c d e)");
  CHECK(prefix_of("a AND b AND c") == "(AND a b c)");
}

TEST_CASE("parser/parentheses keep a same-operator group as its own node", "[parser]") {
  CHECK(prefix_of("(a THEN b) THEN c") == "(THEN (THEN a b) c)");
  CHECK(prefix_of("a THEN (b THEN c)") == "(THEN a (THEN b c))");
  CHECK(prefix_of("((a))") == "a");
  CHECK(prefix_of("(a AND b)") == "(AND a b)");
}

TEST_CASE("parser/a single behavior is a leaf", "[parser]") {
  auto e = parse_expression("  cup  ");
  CHECK(e.kind == node_kind::behavior);
  CHECK(e.name == "cup");
  CHECK(e.children.empty());
}

TEST_CASE("parser/mixed operators are an error naming the position", "[parser]") {
  auto d = parse_error("a THEN b OR c");
  CHECK(d.message == "mixed THEN and OR at 1:8: add parentheses");
  CHECK(d.line == 1);
  CHECK(d.col == 8);
  CHECK(d.level == severity::error);
  CHECK(format(d) == "1:8: error: mixed THEN and OR at 1:8: add parentheses");

  CHECK(parse_error("a OR b AND c").message == "mixed OR and AND at 1:6: add parentheses");
  CHECK(parse_error("x WHILE y THEN z").message == "mixed WHILE and THEN at 1:9: add parentheses");
  // A parenthesised operand sits where its '(' is.
  CHECK(parse_error("a THEN (b OR c) OR d").message == "mixed THEN and OR at 1:8: add parentheses");
  // Inside parentheses the position is of the inner operand.
  CHECK(parse_error("z AND (a THEN b OR c)").message == "mixed THEN and OR at 1:15: add parentheses");
}

TEST_CASE("parser/mixed operators need parentheses even when they differ only in case", "[parser]") {
  // Same operator in another case is the same operator: no error.
  CHECK(prefix_of("a then b THEN c Then d") == "(THEN a b c d)");
  CHECK(parse_error("a then b or c").message == "mixed THEN and OR at 1:8: add parentheses");
}

TEST_CASE("parser/WHILE is binary in infix form", "[parser]") {
  auto e = parse_expression("x WHILE c");
  REQUIRE(e.kind == node_kind::while_node);
  REQUIRE(e.children.size() == 2);
  CHECK(e.children[0].name == "x");
  CHECK(e.children[1].name == "c");

  auto d = parse_error("a WHILE b WHILE c");
  CHECK(d.message == "WHILE at 1:3 takes exactly two operands (x WHILE c), got 3: add parentheses");
  CHECK(d.line == 1);
  CHECK(d.col == 3);
  // Nesting makes it legal.
  CHECK(prefix_of("(a WHILE b) WHILE c") == "(WHILE (WHILE a b) c)");
}

TEST_CASE("parser/WHILE is binary in prefix form", "[parser]") {
  CHECK(prefix_of("(WHILE x c)") == "(WHILE x c)");
  auto three = parse_error("(WHILE a b c)");
  CHECK(three.message == "WHILE at 1:2 takes exactly two children (x and c), got 3");
  CHECK(three.col == 2);
  auto one = parse_error("(WHILE a)");
  CHECK(one.message == "WHILE at 1:2 takes exactly two children (x and c), got 1");
}

TEST_CASE("parser/operators are case-insensitive in both forms", "[parser]") {
  CHECK(prefix_of("a then b") == "(THEN a b)");
  CHECK(prefix_of("a Or b") == "(OR a b)");
  CHECK(prefix_of("a aNd b") == "(AND a b)");
  CHECK(prefix_of("a while b") == "(WHILE a b)");
  CHECK(prefix_of("(then a (or b c) (While d e))") == "(THEN a (OR b c) (WHILE d e))");
  CHECK(operator_from_keyword("tHeN") == node_kind::then_node);
  CHECK(operator_from_keyword("while") == node_kind::while_node);
  CHECK_FALSE(operator_from_keyword("thenx").has_value());
  CHECK_FALSE(operator_from_keyword("").has_value());
}

TEST_CASE("parser/identifiers are [A-Za-z_][A-Za-z0-9_.-]* and not keywords", "[parser]") {
  for (const char* ok : {"a", "_", "Z9", "a.b", "a-b", "left_bread", "_x.y-z_1", "x.", "a--", "THENx", "or_",
                         "AND1", "While-"})
    CHECK(is_identifier(ok));
  for (const char* bad :
       {"", "9a", ".a", "-a", "a b", "a/b", "a$", "THEN", "then", "Or", "AND", "while", "a(b", "é"})
    CHECK_FALSE(is_identifier(bad));

  auto e = parse_expression("_x.y-z_1 AND THENx AND or_");
  REQUIRE(e.children.size() == 3);
  CHECK(e.children[0].name == "_x.y-z_1");
  CHECK(e.children[1].name == "THENx");
  CHECK(e.children[2].name == "or_");
}

TEST_CASE("parser/characters outside identifiers are errors naming the position", "[parser]") {
  auto d = parse_error("a THEN b$");
  CHECK(d.col == 9);
  CHECK_THAT(d.message, Catch::Contains("unexpected character '$'"));
  CHECK(parse_error("1a").col == 1);
  CHECK(parse_error("a THEN -b").col == 8);
  CHECK(parse_error("a THEN .b").col == 8);
}

TEST_CASE("parser/prefix form allows commas between children", "[parser]") {
  const std::string want = "(THEN a b (OR c d))";
  CHECK(prefix_of("(THEN a, b, (OR c, d))") == want);
  CHECK(prefix_of("(THEN a,b,(OR c,d))") == want);
  CHECK(prefix_of("(THEN a b, (OR c d))") == want);
  CHECK(prefix_of("( THEN  a ,\n b\t(OR c d) )") == want);
}

TEST_CASE("parser/misplaced commas in prefix form are errors", "[parser]") {
  auto lead = parse_error("(THEN , a b)");
  CHECK(lead.message == "expected a child before ','");
  CHECK(lead.col == 7);
  auto twice = parse_error("(THEN a,, b)");
  CHECK(twice.col == 9);
  CHECK_THAT(twice.message, Catch::Contains("found ','"));
  // Commas are a prefix-form thing only.
  CHECK(parse_error("a THEN b, c").col == 9);
}

TEST_CASE("parser/goals need two or more children", "[parser]") {
  auto one = parse_error("(THEN a)");
  CHECK(one.message == "THEN at 1:2 has one child: a goal needs two or more");
  auto none = parse_error("(OR)");
  CHECK_THAT(none.message, Catch::Contains("empty OR goal at 1:2"));
  auto parens = parse_error("a THEN ()");
  CHECK(parens.message == "empty parentheses opened at 1:8");
  CHECK(parens.col == 9);
}

TEST_CASE("parser/incomplete and trailing input are errors naming the position", "[parser]") {
  auto dangling = parse_error("a THEN");
  CHECK(dangling.col == 7);
  CHECK(dangling.message == "expected a behavior name or '(' but found end of expression");

  auto unclosed = parse_error("(a THEN b");
  CHECK(unclosed.col == 10);
  CHECK(unclosed.message == "expected ')' to close '(' at 1:1 but found end of expression");

  auto unclosed_prefix = parse_error("(THEN a b");
  CHECK(unclosed_prefix.col == 10);
  CHECK_THAT(unclosed_prefix.message, Catch::Contains("expected ')' to close '(' at 1:1"));

  auto extra_close = parse_error("a THEN b)");
  CHECK(extra_close.col == 9);
  CHECK(extra_close.message == "unexpected ')' after the expression");

  auto two_names = parse_error("a b");
  CHECK(two_names.col == 3);
  CHECK(two_names.message == "unexpected 'b' after the expression");

  auto leading_op = parse_error("THEN a");
  CHECK(leading_op.col == 1);
  CHECK_THAT(leading_op.message, Catch::Contains("found operator THEN"));

  CHECK_THAT(parse_error("").message, Catch::StartsWith("empty expression"));
  CHECK_THAT(parse_error(" \n\t ").message, Catch::StartsWith("empty expression"));
}

TEST_CASE("parser/prefix children must be names or prefix groups", "[parser]") {
  auto d = parse_error("(OR a (b))");
  CHECK(d.col == 7);
  CHECK_THAT(d.message, Catch::Contains("inside OR at 1:2"));
  auto infix_inside = parse_error("(THEN a (b OR c))");
  CHECK(infix_inside.col == 9);
}

TEST_CASE("parser/prefix groups may be operands of an infix expression", "[parser]") {
  CHECK(prefix_of("c AND (THEN a b)") == "(AND c (THEN a b))");
  CHECK(prefix_of("c AND (THEN a b) AND d") == "(AND c (THEN a b) d)");
}

TEST_CASE("parser/error positions count lines and columns of multi-line text", "[parser]") {
  auto d = parse_error("a THEN\n  b OR c");
  CHECK(d.line == 2);
  CHECK(d.col == 3);
  CHECK(d.message == "mixed THEN and OR at 2:3: add parentheses");

  auto e = parse_error("(THEN a\n\n   (OR b))");
  CHECK(e.line == 3);
  CHECK(e.col == 5);
  CHECK(e.message == "OR at 3:5 has one child: a goal needs two or more");

  auto f = parse_error("a AND\nb AND\n    c $");
  CHECK(f.line == 3);
  CHECK(f.col == 7);
}

TEST_CASE("parser/positions map into the enclosing file by the text origin", "[parser]") {
  text_origin o{"task.yaml", 4, 10};
  auto d = parse_error("a THEN b OR c", o);
  CHECK(d.file == "task.yaml");
  CHECK(d.line == 4);
  CHECK(d.col == 17);
  CHECK(d.message == "mixed THEN and OR at 4:17: add parentheses");
  CHECK(format(d) == "task.yaml:4:17: error: mixed THEN and OR at 4:17: add parentheses");

  // Later lines of the text start at column 1 of the file.
  auto m = parse_error("a THEN\n  b OR c", o);
  CHECK(m.line == 5);
  CHECK(m.col == 3);
}

TEST_CASE("parser/nodes carry the positions of their text", "[parser]") {
  auto e = parse_expression("a THEN\n  (b OR c)");
  CHECK(e.pos.line == 1);
  CHECK(e.pos.col == 1);
  REQUIRE(e.children.size() == 2);
  CHECK(e.children[1].pos.line == 2);
  CHECK(e.children[1].pos.col == 3);  // at its '('
  CHECK(e.children[1].children[1].pos.col == 9);
  // A leaf in redundant parentheses sits where its text starts, at '('.
  auto r = parse_expression("a THEN (b)");
  CHECK(r.children[1].name == "b");
  CHECK(r.children[1].pos.col == 8);

  auto p = parse_expression("(THEN a (OR b c))", text_origin{"f", 2, 5});
  CHECK(p.pos.line == 2);
  CHECK(p.pos.col == 5);
  CHECK(p.children[1].pos.col == 13);
  CHECK(p.children[1].children[0].pos.col == 17);
}

TEST_CASE("parser/same_tree compares kinds, names and children, not positions", "[parser]") {
  auto a = parse_expression("a THEN (b OR c)");
  auto b = parse_expression("(THEN\n a\n (OR b c))");
  CHECK(same_tree(a, b));
  CHECK_FALSE(same_tree(a, parse_expression("a THEN (c OR b)")));
  CHECK_FALSE(same_tree(a, parse_expression("a AND (b OR c)")));
  CHECK_FALSE(same_tree(a, parse_expression("a THEN (b OR c OR d)")));
  CHECK_FALSE(same_tree(a, parse_expression("a THEN (b OR x)")));
}

TEST_CASE("parser/printers give the canonical prefix and a bare top-level infix", "[parser]") {
  auto e = expr::goal(node_kind::and_node,
                      {expr::goal(node_kind::then_node, {expr::leaf("a"), expr::leaf("b")}), expr::leaf("c"),
                       expr::goal(node_kind::while_node, {expr::leaf("x"), expr::leaf("h")})});
  CHECK(to_prefix(e) == "(AND (THEN a b) c (WHILE x h))");
  CHECK(to_infix(e) == "(a THEN b) AND c AND (x WHILE h)");
  CHECK(to_prefix(expr::leaf("solo")) == "solo");
  CHECK(to_infix(expr::leaf("solo")) == "solo");
}

// ---------------------------------------------------------------------------------------------
// Property: random trees printed and parsed back are the same tree.

namespace {

struct tree_gen {
  std::mt19937 rng;
  explicit tree_gen(unsigned seed) : rng(seed) {}

  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

  std::string name() {
    static const std::vector<std::string> tricky{"Then_", "ORx", "and.1",    "WHILE-", "_",
                                                 "x.",    "a--", "thenthen", "O",      "AN"};
    if (uniform(0, 9) == 0)
      return tricky[static_cast<size_t>(uniform(0, static_cast<int>(tricky.size()) - 1))];
    static const std::string first = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_";
    static const std::string rest = first + "0123456789.-";
    for (;;) {
      std::string s(1, first[static_cast<size_t>(uniform(0, static_cast<int>(first.size()) - 1))]);
      int len = uniform(0, 6);
      for (int i = 0; i < len; ++i)
        s += rest[static_cast<size_t>(uniform(0, static_cast<int>(rest.size()) - 1))];
      if (is_identifier(s)) return s;
    }
  }

  expr tree(int depth, int max_depth) {
    if (depth >= max_depth || (depth > 0 && uniform(0, 99) < 20 + depth * 12)) return expr::leaf(name());
    static const node_kind kinds[] = {node_kind::then_node, node_kind::or_node, node_kind::and_node,
                                      node_kind::while_node};
    node_kind k = kinds[uniform(0, 3)];
    int n = k == node_kind::while_node ? 2 : uniform(2, 5);
    std::vector<expr> kids;
    for (int i = 0; i < n; ++i) kids.push_back(tree(depth + 1, max_depth));
    return expr::goal(k, std::move(kids));
  }

  // Whitespace of any kind between tokens, sometimes a newline.
  std::string space() {
    switch (uniform(0, 5)) {
      case 0:
        return "  ";
      case 1:
        return "\n";
      case 2:
        return "\t";
      case 3:
        return " \n   ";
      default:
        return " ";
    }
  }
  std::string keyword(node_kind k) {
    std::string s(to_string(k));
    for (auto& c : s)
      if (uniform(0, 1)) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }
  // A prefix text with random operator case, optional commas and random whitespace.
  std::string noisy_prefix(const expr& e) {
    if (e.kind == node_kind::behavior) return e.name;
    std::string out = "(" + (uniform(0, 3) == 0 ? std::string(" ") : std::string()) + keyword(e.kind);
    for (size_t i = 0; i < e.children.size(); ++i) {
      if (i > 0 && uniform(0, 1)) out += uniform(0, 1) ? "," : " ,";
      out += space() + noisy_prefix(e.children[i]);
    }
    return out + (uniform(0, 3) == 0 ? " )" : ")");
  }
  // An infix text with random operator case, random whitespace, redundant parentheses.
  std::string noisy_infix(const expr& e, bool top) {
    if (e.kind == node_kind::behavior) return uniform(0, 9) == 0 ? "(" + e.name + ")" : e.name;
    std::string out;
    for (size_t i = 0; i < e.children.size(); ++i) {
      if (i > 0) out += space() + keyword(e.kind) + space();
      out += noisy_infix(e.children[i], false);
    }
    return top && uniform(0, 1) ? out : "(" + out + ")";
  }
};

void collect_leaves(const expr& e, std::vector<const expr*>& out) {
  if (e.kind == node_kind::behavior) out.push_back(&e);
  for (const auto& c : e.children) collect_leaves(c, out);
}

}  // namespace

TEST_CASE("parser/random trees survive to_prefix and to_infix round trips", "[parser][property]") {
  tree_gen gen(20240611u);
  int goals_seen = 0;
  for (int i = 0; i < 3000; ++i) {
    expr t = gen.tree(0, 1 + i % 6);
    const std::string prefix = to_prefix(t);
    const std::string infix = to_infix(t);
    INFO("tree " << i << ": " << prefix);
    expr from_prefix = parse_expression(prefix);
    expr from_infix = parse_expression(infix);
    REQUIRE(same_tree(from_prefix, t));
    REQUIRE(same_tree(from_infix, t));
    // Printing is a fixed point: the canonical form of the parsed text is the text.
    REQUIRE(to_prefix(from_infix) == prefix);
    REQUIRE(to_infix(from_prefix) == infix);
    goals_seen += t.kind == node_kind::behavior ? 0 : 1;
  }
  CHECK(goals_seen > 2000);  // the generator really makes trees, not only leaves
}

TEST_CASE("parser/random trees in noisy text parse to the same tree with leaf positions",
          "[parser][property]") {
  tree_gen gen(7u);
  for (int i = 0; i < 2000; ++i) {
    expr t = gen.tree(0, 1 + i % 5);
    const std::string texts[] = {gen.noisy_prefix(t), gen.noisy_infix(t, true)};
    for (const auto& text : texts) {
      INFO("tree " << i << ": " << to_prefix(t) << "\ntext:\n" << text);
      expr back = parse_expression(text);
      REQUIRE(same_tree(back, t));
      // Every leaf's position points at its name in the text, or at the '(' of redundant
      // parentheses around it (a node sits where its text starts).
      std::vector<const expr*> leaves;
      collect_leaves(back, leaves);
      for (const expr* leaf : leaves) {
        size_t off = offset_of(text, leaf->pos);
        if (text[off] == '(') off = text.find_first_not_of("( \t\n", off);
        REQUIRE(text.compare(off, leaf->name.size(), leaf->name) == 0);
      }
    }
  }
}

TEST_CASE("parser/randomly broken prefix texts are errors, never crashes or wrong trees",
          "[parser][property]") {
  tree_gen gen(99u);
  int errors = 0;
  for (int i = 0; i < 1500; ++i) {
    expr t = gen.tree(0, 1 + i % 4);
    if (t.kind == node_kind::behavior) continue;
    std::string text = to_prefix(t);
    // Drop the last ')': the text is always incomplete.
    text.pop_back();
    INFO(text);
    try {
      (void)parse_expression(text);
      FAIL("parsed an unclosed expression");
    } catch (const task_error& e) {
      REQUIRE(e.diagnostics().size() == 1);
      CHECK(e.diagnostics()[0].line == 1);
      CHECK(e.diagnostics()[0].col == static_cast<int>(text.size()) + 1);
      ++errors;
    }
  }
  CHECK(errors > 1000);
}
