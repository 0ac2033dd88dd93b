#pragma once
// The task language of docs/semantics.md §1, in its infix and prefix forms.
//
//   infix:  a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))
//   prefix: (THEN a (AND (OR b c) (THEN d e (WHILE f g))))
//
// A chain of one operator is one n-ary node; different operators at one level without
// parentheses are an error naming the position; WHILE is binary; operators in any case;
// commas between prefix children are allowed. The form is told by the text: a '(' followed
// by an operator keyword starts the prefix form.

#include <string_view>

#include "teamtree/task/diagnostic.hpp"
#include "teamtree/task/expr.hpp"

namespace teamtree::task {

/// Where an expression sits in a larger file, so that errors name file:line:col of the file.
struct text_origin {
  std::string file;
  int line = 1;  // position of the expression's first character
  int col = 1;
};

/// Parses one expression; throws task_error with the position of the first problem.
expr parse_expression(std::string_view text, const text_origin& origin = {});

/// True for `[A-Za-z_][A-Za-z0-9_.-]*` that is not an operator keyword.
bool is_identifier(std::string_view word);

}  // namespace teamtree::task
