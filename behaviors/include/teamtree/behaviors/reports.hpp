#pragma once
// What work outside the process reports (docs/controller-protocol.md): a controller's
// messages over the endpoint and a command's JSON lines on its stdout. Read once, here, by a
// pure function; applied to a run by apply_report.

#include <optional>
#include <string>
#include <string_view>

#include "teamtree/behaviors/behavior.hpp"
#include "teamtree/task/params.hpp"

namespace teamtree::behaviors {

/// The protocol's version (docs/controller-protocol.md).
inline constexpr int protocol_version = 1;
/// Bytes of one line or frame of the protocol, and of a command's stdout line.
inline constexpr std::size_t max_report_bytes = 64 * 1024;

enum class report_kind { hello, progress, succeeded, failed, achieved, lost, value, set, claim, ping };

std::string_view to_string(report_kind k);

struct report {
  report_kind kind = report_kind::ping;
  std::string run;           // progress, succeeded, failed, achieved, lost
  double fraction = -1;      // progress: 0..1, or -1 when not given
  std::string text;          // progress: note; failed: reason; set: predicate; value: name;
                             // claim: node; hello: robot
  task::value val;           // value: the value; set: true/false; hello: kinds
  int protocol = 0;          // hello
  std::string name;          // hello: the controller's name, for logs
  bool wants_state = false;  // hello: send `state` messages
};

/// Reads one message; nothing, with `error` set, when it is not one of the protocol's.
/// `needs_run`: the kinds that name a run must carry one (a command's stdout needs none).
std::optional<report> parse_report(std::string_view line, std::string& error, bool needs_run = true);

/// What a report does to a run: progress, a world value or predicate, achieved/lost,
/// succeeded/failed. (hello, claim and ping are the endpoint's.)
void apply_report(behavior_context& ctx, const report& r);

}  // namespace teamtree::behaviors
