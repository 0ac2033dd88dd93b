#include "teamtree/task/printer.hpp"

namespace teamtree::task {

std::string to_prefix(const expr& e) {
  if (e.kind == node_kind::behavior) return e.name;
  std::string out = "(";
  out += to_string(e.kind);
  for (const auto& c : e.children) out += " " + to_prefix(c);
  return out + ")";
}

namespace {
std::string infix_operand(const expr& e) {
  return e.kind == node_kind::behavior ? e.name : "(" + to_infix(e) + ")";
}
}  // namespace

std::string to_infix(const expr& e) {
  if (e.kind == node_kind::behavior) return e.name;
  std::string out;
  std::string op = " " + std::string(to_string(e.kind)) + " ";
  for (size_t i = 0; i < e.children.size(); ++i) {
    if (i > 0) out += op;
    out += infix_operand(e.children[i]);
  }
  return out;
}

}  // namespace teamtree::task
