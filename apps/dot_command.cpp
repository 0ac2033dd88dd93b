// `teamtree dot FILE | --expr EXPR [-o OUT]`: the tree as Graphviz DOT, or rendered.

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "task_input.hpp"
#include "teamtree/task/dot.hpp"

extern char** environ;

namespace teamtree::cli {

namespace {

struct dot_options {
  task_source src;
  std::string out;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Runs Graphviz on the DOT text; false with a message when it is missing or fails.
int render(const std::string& dot, const std::string& out, const std::string& format) {
  std::string tmp = out + ".dot.tmp";
  {
    std::ofstream f(tmp);
    if (!f) {
      std::cerr << "error: cannot write " << tmp << "\n";
      return run_failed;
    }
    f << dot;
  }
  std::string fmt = "-T" + format;
  std::vector<char*> argv{const_cast<char*>("dot"),       fmt.data(), const_cast<char*>("-o"),
                          const_cast<char*>(out.c_str()), tmp.data(), nullptr};
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, "dot", nullptr, nullptr, argv.data(), environ);
  int status = 0;
  if (rc == 0) waitpid(pid, &status, 0);
  std::remove(tmp.c_str());
  if (rc != 0) {
    std::cerr << "error: Graphviz 'dot' not found: install graphviz to render " << out
              << ", or write a .dot file\n";
    return run_failed;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "error: Graphviz 'dot' failed to render " << out << "\n";
    return run_failed;
  }
  return ok;
}

int run_dot(const dot_options& o) {
  auto loaded = load_or_report(o.src);
  if (!loaded) return bad_input;
  task_input& in = *loaded;
  std::string dot = task::to_dot(task::task_tree::build(in.task));
  if (o.out.empty() || o.out == "-") {
    std::cout << dot;
    return ok;
  }
  for (const char* f : {"svg", "png", "pdf"})
    if (ends_with(o.out, std::string(".") + f)) return render(dot, o.out, f);
  std::ofstream f(o.out);
  if (!f) {
    std::cerr << "error: cannot write " << o.out << "\n";
    return run_failed;
  }
  f << dot;
  return ok;
}

}  // namespace

command add_dot_command(CLI::App& app) {
  auto o = std::make_shared<dot_options>();
  CLI::App* sub = app.add_subcommand("dot", "Draw the task tree as Graphviz DOT (or SVG/PNG/PDF with -o)");
  add_task_source(sub, o->src);
  sub->add_option("--output,-o", o->out,
                  "Output file: .dot (default stdout), or .svg/.png/.pdf rendered by Graphviz");
  return [o] { return run_dot(*o); };
}

}  // namespace teamtree::cli
