// `teamtree gantt TRACE.jsonl [-o out.svg|out.png] [--width PX]`: the run's Gantt chart.

#include "gantt_command.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "teamtree/view/gantt.hpp"
#include "teamtree/view/trace_file.hpp"

extern char** environ;

namespace teamtree::cli {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// rsvg-convert (librsvg2-bin) turns the SVG into a PNG.
int to_png(const std::string& svg, const std::string& out) {
  std::string tmp = out + ".svg.tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!(f << svg)) {
      std::cerr << "error: cannot write " << tmp << "\n";
      return bad_input;
    }
  }
  std::vector<char*> argv{const_cast<char*>("rsvg-convert"), const_cast<char*>("-o"),
                          const_cast<char*>(out.c_str()), tmp.data(), nullptr};
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, "rsvg-convert", nullptr, nullptr, argv.data(), environ);
  int status = 0;
  if (rc == 0) waitpid(pid, &status, 0);
  std::remove(tmp.c_str());
  if (rc != 0) {
    std::cerr << "error: 'rsvg-convert' not found: install librsvg2-bin to write " << out
              << ", or write an .svg file\n";
    return run_failed;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "error: 'rsvg-convert' failed to convert the chart to " << out << "\n";
    return run_failed;
  }
  return ok;
}

struct gantt_cli_options {
  std::string trace;
  std::string out;
  int width = 1000;
};

}  // namespace

std::string trace_error_line(const std::string& what, const std::string& origin) {
  std::size_t colon = what.rfind(origin, 0) == 0 ? what.find(": ", origin.size()) : std::string::npos;
  if (colon == std::string::npos) return "error: " + what;
  return what.substr(0, colon + 2) + "error: " + what.substr(colon + 2);
}

int write_gantt(const view::trace_doc& doc, const std::string& out, int width) {
  view::gantt_options opt;
  opt.width = width;
  std::string svg = view::gantt_svg(doc, opt);
  if (out.empty() || out == "-") {
    std::cout << svg;
    return ok;
  }
  if (ends_with(out, ".png")) return to_png(svg, out);
  std::ofstream f(out, std::ios::binary);
  if (!(f << svg)) {
    std::cerr << "error: cannot write " << out << "\n";
    return bad_input;
  }
  return ok;
}

command add_gantt_command(CLI::App& app) {
  auto o = std::make_shared<gantt_cli_options>();
  CLI::App* sub =
      app.add_subcommand("gantt", "Draw a run's trace (--trace FILE) as a Gantt chart: SVG, or PNG");
  sub->add_option("trace", o->trace,
                  "Trace file as `run`, `robot` or `launch` --trace writes it ('-': stdin)")
      ->required();
  sub->add_option("--output,-o", o->out, "Output file: .svg (default stdout), or .png (needs rsvg-convert)");
  sub->add_option("--width", o->width, "Width in pixels (default 1000)")->check(CLI::Range(400, 20000));
  return [o] {
    view::trace_doc doc;
    try {
      doc = view::read_trace_file(o->trace);
    } catch (const std::exception& e) {
      std::cerr << trace_error_line(e.what(), o->trace == "-" ? "<stdin>" : o->trace) << "\n";
      return static_cast<int>(bad_input);
    }
    return write_gantt(doc, o->out, o->width);
  };
}

}  // namespace teamtree::cli
