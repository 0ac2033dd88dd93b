#include "teamtree/task/printer.hpp"

namespace teamtree::task {

// Both printers walk with an explicit stack: a tree built in code may be deeper than the
// parser allows, and the output is built once, left to right (no string copied per level).

std::string to_prefix(const expr& e) {
  struct frame {
    const expr* e;
    size_t next;
  };
  std::string out;
  std::vector<frame> stack;
  auto enter = [&](const expr& x) {
    if (x.kind == node_kind::behavior) {
      out += x.name;
      return;
    }
    out += '(';
    out += to_string(x.kind);
    stack.push_back({&x, 0});
  };
  enter(e);
  while (!stack.empty()) {
    frame& f = stack.back();
    if (f.next == f.e->children.size()) {
      out += ')';
      stack.pop_back();
      continue;
    }
    const expr& c = f.e->children[f.next++];
    out += ' ';
    enter(c);  // may grow the stack: `f` is not used after this
  }
  return out;
}

std::string to_infix(const expr& e) {
  // Goal children in parentheses; the top level bare.
  struct frame {
    const expr* e;
    size_t next;
    bool wrapped;
  };
  std::string out;
  std::vector<frame> stack;
  auto enter = [&](const expr& x, bool wrapped) {
    if (x.kind == node_kind::behavior) {
      out += x.name;
      return;
    }
    if (wrapped) out += '(';
    stack.push_back({&x, 0, wrapped});
  };
  enter(e, false);
  while (!stack.empty()) {
    frame& f = stack.back();
    if (f.next == f.e->children.size()) {
      if (f.wrapped) out += ')';
      stack.pop_back();
      continue;
    }
    if (f.next > 0) {
      out += ' ';
      out += to_string(f.e->kind);
      out += ' ';
    }
    const expr& c = f.e->children[f.next++];
    enter(c, true);
  }
  return out;
}

}  // namespace teamtree::task
