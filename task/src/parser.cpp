#include "teamtree/task/parser.hpp"

#include <cctype>

#include "teamtree/task/limits.hpp"
#include "teamtree/task/params.hpp"
#include "utf8.hpp"

namespace teamtree::task {

namespace {

bool ident_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
}
bool is_space(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}
bool is_punct(char c) {
  return c == '(' || c == ')' || c == ',';
}

enum class tok { ident, op, lparen, rparen, comma, end };

struct token {
  tok type = tok::end;
  std::string_view text;  // into the parsed text
  std::string call;       // a leaf written as a call: its canonical text
  node_kind op = node_kind::behavior;
  source_pos pos;
};

// Recursive descent over tokens lexed on demand (two of lookahead), so that the first problem
// in the text is the one reported and a runaway input stops at its first limit. Positions are
// mapped to the enclosing file. Recursion is bounded: every level of it opens a '(', and
// limits::max_depth of those is all the text may nest.
class parser {
 public:
  parser(std::string_view text, const text_origin& origin) : text_(text), origin_(origin) {
    ahead_.reserve(2);  // peek() hands out references: they must not move
  }

  expr parse() {
    if (peek().type == tok::end) fail(peek().pos, "empty expression: expected a behavior name or '('");
    expr e = parse_infix();  // a prefix group is an operand like any other
    if (peek().type != tok::end) fail(peek().pos, "unexpected " + describe(peek()) + " after the expression");
    return e;
  }

 private:
  [[noreturn]] void fail(source_pos pos, std::string msg) const {
    throw task_error(diagnostic{severity::error, origin_.file, pos.line, pos.col, std::move(msg)});
  }

  source_pos at(int line, int col) const {
    // The first line of the text starts at origin_.col; later lines at column 1.
    return source_pos{origin_.line + line - 1, line == 1 ? origin_.col + col - 1 : col};
  }

  static std::string pos_text(source_pos p) { return std::to_string(p.line) + ":" + std::to_string(p.col); }

  static std::string describe(const token& t) {
    switch (t.type) {
      case tok::ident:
        return quote(t.text);
      case tok::op:
        return "operator " + std::string(t.text);
      case tok::lparen:
        return "'('";
      case tok::rparen:
        return "')'";
      case tok::comma:
        return "','";
      case tok::end:
        return "end of expression";
    }
    return "token";
  }

  // One token from the text at the cursor.
  token lex() {
    while (i_ < text_.size() && is_space(text_[i_])) {
      if (text_[i_] == '\n') {
        ++line_;
        col_ = 1;
      } else {
        ++col_;
      }
      ++i_;
    }
    token t;
    t.pos = at(line_, col_);
    if (i_ == text_.size()) return t;
    const char c = text_[i_];
    if (is_punct(c)) {
      t.type = c == '(' ? tok::lparen : c == ')' ? tok::rparen : tok::comma;
      t.text = text_.substr(i_, 1);
      ++i_;
      ++col_;
      return t;
    }
    // A word runs to the next space or bracket; it must be a name or an operator. Its length
    // is checked first, so a long word with a stray character names the limit it broke.
    size_t j = i_;
    while (j < text_.size() && !is_space(text_[j]) && !is_punct(text_[j])) ++j;
    const std::string_view word = text_.substr(i_, j - i_);
    if (word.size() > limits::max_name_length && utf8_length(word) > limits::max_name_length)
      fail(t.pos, "name longer than " + std::to_string(limits::max_name_length) +
                      " characters (the limit): " + quote(word));
    for (size_t k = 0; k < word.size(); ++k) {
      if (k == 0 ? ident_start(word[k]) : ident_char(word[k])) continue;
      const size_t n = detail::utf8_sequence(word, k);
      fail(at(line_, col_ + static_cast<int>(k)), "unexpected character " +
                                                      quote(word.substr(k, n == 0 ? 1 : n)) +
                                                      ": expected a behavior name, an operator, '(' or ')'");
    }
    t.text = word;
    if (auto k = operator_from_keyword(word)) {
      t.type = tok::op;
      t.op = *k;
    } else {
      t.type = tok::ident;
      // A name followed at once by '(' is a call: `goto(table)` (no space between).
      if (j < text_.size() && text_[j] == '(') return lex_call(t, j);
    }
    col_ += static_cast<int>(word.size());
    i_ = j;
    return t;
  }

  // The call that starts at the cursor and whose '(' is at `open`: to its matching ')'.
  token lex_call(token t, size_t open) {
    const size_t room = limits::max_call_length - std::min(limits::max_call_length, open - i_);
    const size_t j = balanced_end(text_, open, room);
    if (j == std::string_view::npos) {
      if (balanced_end(text_, open) != std::string_view::npos)
        fail(t.pos,
             "call longer than " + std::to_string(limits::max_call_length) + " characters (the limit)");
      fail(t.pos, "expected ')' to close the arguments of " + quote(t.text));
    }
    const std::string_view text = text_.substr(i_, j + 1 - i_);
    call_error err;
    auto c = parse_call(text, err);
    if (!c) fail(advance_to(i_ + err.offset), err.message + " in " + quote(text));
    t.text = text;
    t.call = call_text(*c);
    advance_to(j + 1);
    return t;
  }

  // Moves the cursor to `to`, counting lines and columns; the position it reaches.
  source_pos advance_to(size_t to) {
    for (; i_ < to && i_ < text_.size(); ++i_) {
      if (text_[i_] == '\n') {
        ++line_;
        col_ = 1;
      } else {
        ++col_;
      }
    }
    return at(line_, col_);
  }

  const token& peek(size_t ahead = 0) {
    while (ahead_.size() <= ahead) {
      if (!ahead_.empty() && ahead_.back().type == tok::end) return ahead_.back();
      ahead_.push_back(lex());
    }
    return ahead_[ahead];
  }
  token take() {
    token t = peek();
    if (t.type != tok::end) ahead_.erase(ahead_.begin());
    return t;
  }

  bool peek_is_prefix() { return peek().type == tok::lparen && peek(1).type == tok::op; }

  // Every node made, leaf or goal, counts towards limits::max_nodes.
  void count_node(source_pos pos) {
    if (++nodes_ > limits::max_nodes)
      fail(pos, "more than " + std::to_string(limits::max_nodes) + " nodes (the limit)");
  }

  // One more level of '(' for as long as it lives.
  class level {
   public:
    level(parser& p, source_pos open) : p_(p) {
      if (++p_.depth_ > limits::max_depth)
        p_.fail(open, "nesting deeper than " + std::to_string(limits::max_depth) + " levels (the limit)");
    }
    ~level() { --p_.depth_; }
    level(const level&) = delete;
    level& operator=(const level&) = delete;

   private:
    parser& p_;
  };

  expr leaf(const token& id) {
    count_node(id.pos);
    return expr::leaf(id.call.empty() ? std::string(id.text) : id.call, id.pos);
  }

  // infix := operand (OP operand)*, one operator kind per level.
  expr parse_infix() {
    std::vector<expr> operands;
    operands.push_back(parse_operand());
    std::optional<token> first_op;
    while (peek().type == tok::op) {
      token op = take();
      if (first_op && op.op != first_op->op)
        fail(operands.back().pos, "mixed " + std::string(to_string(first_op->op)) + " and " +
                                      std::string(to_string(op.op)) + " at " + pos_text(operands.back().pos) +
                                      ": add parentheses");
      if (!first_op) {
        first_op = op;
        count_node(operands.front().pos);
      }
      operands.push_back(parse_operand());
    }
    if (!first_op) return std::move(operands.front());
    if (first_op->op == node_kind::while_node && operands.size() != 2)
      fail(first_op->pos, "WHILE at " + pos_text(first_op->pos) +
                              " takes exactly two operands (x WHILE c), got " +
                              std::to_string(operands.size()) + ": add parentheses");
    source_pos pos = operands.front().pos;
    return expr::goal(first_op->op, std::move(operands), pos);
  }

  expr parse_operand() {
    const token& t = peek();
    if (t.type == tok::ident) return leaf(take());
    if (t.type == tok::lparen) {
      if (peek_is_prefix()) return parse_prefix();
      token open = take();
      level nested(*this, open.pos);
      if (peek().type == tok::rparen) fail(peek().pos, "empty parentheses opened at " + pos_text(open.pos));
      expr inner = parse_infix();
      expect_close(open);
      // Parentheses group; the node sits where its text starts, at '('.
      inner.pos = open.pos;
      return inner;
    }
    fail(t.pos, "expected a behavior name or '(' but found " + describe(t));
  }

  void expect_close(const token& open) {
    if (peek().type != tok::rparen)
      fail(peek().pos,
           "expected ')' to close '(' at " + pos_text(open.pos) + " but found " + describe(peek()));
    take();
  }

  // prefix := '(' OP child (','? child)* ')'
  expr parse_prefix() {
    token open = take();
    level nested(*this, open.pos);
    token op = take();
    count_node(open.pos);
    std::vector<expr> children;
    while (peek().type != tok::rparen) {
      if (peek().type == tok::comma) {
        if (children.empty()) fail(peek().pos, "expected a child before ','");
        take();
      }
      const token& t = peek();
      if (t.type == tok::ident) {
        children.push_back(leaf(take()));
      } else if (t.type == tok::lparen && peek(1).type == tok::op) {
        children.push_back(parse_prefix());
      } else if (t.type == tok::end) {
        fail(t.pos, "expected ')' to close '(' at " + pos_text(open.pos) + " but found end of expression");
      } else {
        fail(t.pos, "expected a behavior name or '(OPERATOR ...' inside " + std::string(to_string(op.op)) +
                        " at " + pos_text(op.pos) + " but found " + describe(t));
      }
    }
    take();
    check_arity(op.op, children.size(), op.pos);
    return expr::goal(op.op, std::move(children), open.pos);
  }

  void check_arity(node_kind k, size_t n, source_pos pos) const {
    if (k == node_kind::while_node && n != 2)
      fail(pos,
           "WHILE at " + pos_text(pos) + " takes exactly two children (x and c), got " + std::to_string(n));
    if (n == 0) fail(pos, "empty " + std::string(to_string(k)) + " goal at " + pos_text(pos));
    if (n == 1)
      fail(pos,
           std::string(to_string(k)) + " at " + pos_text(pos) + " has one child: a goal needs two or more");
  }

  std::string_view text_;
  text_origin origin_;
  size_t i_ = 0;  // the lexer's cursor, at line_:col_ of the text
  int line_ = 1;
  int col_ = 1;
  std::vector<token> ahead_;  // lexed, not yet taken: at most two
  int depth_ = 0;
  size_t nodes_ = 0;
};

}  // namespace

expr parse_expression(std::string_view text, const text_origin& origin) {
  return parser(text, origin).parse();
}

bool is_identifier(std::string_view word) {
  if (word.empty() || !ident_start(word[0])) return false;
  for (char c : word)
    if (!ident_char(c)) return false;
  return !operator_from_keyword(word).has_value();
}

}  // namespace teamtree::task
