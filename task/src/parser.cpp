#include "teamtree/task/parser.hpp"

#include <cctype>

namespace teamtree::task {

namespace {

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
}

enum class tok { ident, op, lparen, rparen, comma, end };

struct token {
  tok type = tok::end;
  std::string text;
  node_kind op = node_kind::behavior;
  source_pos pos;
};

// Recursive descent over a token stream; positions are mapped to the enclosing file.
class parser {
public:
  parser(std::string_view text, const text_origin& origin) : text_(text), origin_(origin) {
    tokenize();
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

  static std::string pos_text(source_pos p) {
    return std::to_string(p.line) + ":" + std::to_string(p.col);
  }

  static std::string describe(const token& t) {
    switch (t.type) {
      case tok::ident: return "'" + t.text + "'";
      case tok::op: return "operator " + t.text;
      case tok::lparen: return "'('";
      case tok::rparen: return "')'";
      case tok::comma: return "','";
      case tok::end: return "end of expression";
    }
    return "token";
  }

  void tokenize() {
    int line = 1, col = 1;
    size_t i = 0;
    while (i < text_.size()) {
      char c = text_[i];
      if (c == '\n') {
        ++line;
        col = 1;
        ++i;
        continue;
      }
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++col;
        ++i;
        continue;
      }
      token t;
      t.pos = at(line, col);
      if (c == '(' || c == ')' || c == ',') {
        t.type = c == '(' ? tok::lparen : c == ')' ? tok::rparen : tok::comma;
        t.text = std::string(1, c);
        ++i;
        ++col;
      } else if (ident_start(c)) {
        size_t j = i;
        while (j < text_.size() && ident_char(text_[j])) ++j;
        t.text = std::string(text_.substr(i, j - i));
        if (auto k = operator_from_keyword(t.text)) {
          t.type = tok::op;
          t.op = *k;
        } else {
          t.type = tok::ident;
        }
        col += static_cast<int>(j - i);
        i = j;
      } else {
        fail(t.pos, std::string("unexpected character '") + c +
                        "': expected a behavior name, an operator, '(' or ')'");
      }
      tokens_.push_back(std::move(t));
    }
    token end;
    end.pos = at(line, col);
    tokens_.push_back(end);
  }

  const token& peek(size_t ahead = 0) const {
    size_t i = std::min(next_ + ahead, tokens_.size() - 1);
    return tokens_[i];
  }
  token take() {
    token t = peek();
    if (next_ < tokens_.size() - 1) ++next_;
    return t;
  }

  bool peek_is_prefix() const { return peek().type == tok::lparen && peek(1).type == tok::op; }

  // infix := operand (OP operand)*, one operator kind per level.
  expr parse_infix() {
    std::vector<expr> operands;
    operands.push_back(parse_operand());
    std::optional<token> first_op;
    while (peek().type == tok::op) {
      token op = take();
      if (first_op && op.op != first_op->op)
        fail(operands.back().pos, "mixed " + std::string(to_string(first_op->op)) + " and " +
                                      std::string(to_string(op.op)) + " at " +
                                      pos_text(operands.back().pos) + ": add parentheses");
      if (!first_op) first_op = op;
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
    if (t.type == tok::ident) {
      token id = take();
      return expr::leaf(id.text, id.pos);
    }
    if (t.type == tok::lparen) {
      if (peek_is_prefix()) return parse_prefix();
      token open = take();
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
      fail(peek().pos, "expected ')' to close '(' at " + pos_text(open.pos) + " but found " +
                           describe(peek()));
    take();
  }

  // prefix := '(' OP child (','? child)* ')'
  expr parse_prefix() {
    token open = take();
    token op = take();
    std::vector<expr> children;
    while (peek().type != tok::rparen) {
      if (peek().type == tok::comma) {
        if (children.empty()) fail(peek().pos, "expected a child before ','");
        take();
      }
      const token& t = peek();
      if (t.type == tok::ident) {
        token id = take();
        children.push_back(expr::leaf(id.text, id.pos));
      } else if (t.type == tok::lparen && peek(1).type == tok::op) {
        children.push_back(parse_prefix());
      } else if (t.type == tok::end) {
        fail(t.pos, "expected ')' to close '(' at " + pos_text(open.pos) + " but found end of expression");
      } else {
        fail(t.pos, "expected a behavior name or '(OPERATOR ...' inside " +
                        std::string(to_string(op.op)) + " at " + pos_text(op.pos) +
                        " but found " + describe(t));
      }
    }
    take();
    check_arity(op.op, children.size(), op.pos);
    return expr::goal(op.op, std::move(children), open.pos);
  }

  void check_arity(node_kind k, size_t n, source_pos pos) const {
    if (k == node_kind::while_node && n != 2)
      fail(pos, "WHILE at " + pos_text(pos) + " takes exactly two children (x and c), got " +
                    std::to_string(n));
    if (n == 0) fail(pos, "empty " + std::string(to_string(k)) + " goal at " + pos_text(pos));
    if (n == 1)
      fail(pos, std::string(to_string(k)) + " at " + pos_text(pos) +
                    " has one child: a goal needs two or more");
  }

  std::string_view text_;
  text_origin origin_;
  std::vector<token> tokens_;
  size_t next_ = 0;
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
