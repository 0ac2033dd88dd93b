#include "teamtree/behaviors/reports.hpp"

namespace teamtree::behaviors {

std::string_view to_string(report_kind k) {
  switch (k) {
    case report_kind::hello:
      return "hello";
    case report_kind::progress:
      return "progress";
    case report_kind::succeeded:
      return "succeeded";
    case report_kind::failed:
      return "failed";
    case report_kind::achieved:
      return "achieved";
    case report_kind::lost:
      return "lost";
    case report_kind::value:
      return "value";
    case report_kind::set:
      return "set";
    case report_kind::claim:
      return "claim";
    case report_kind::ping:
      return "ping";
  }
  return "?";
}

namespace {

bool string_field(const task::value& m, const char* key, std::string& out, std::string& error,
                  bool required) {
  auto it = m.find(key);
  if (it == m.end()) {
    if (required) error = std::string("missing \"") + key + "\"";
    return !required;
  }
  if (!it->is_string()) {
    error = std::string("\"") + key + "\" must be a string";
    return false;
  }
  out = it->get<std::string>();
  if (out.size() > 4096) {
    error = std::string("\"") + key + "\" is longer than 4096 bytes";
    return false;
  }
  return true;
}

}  // namespace

std::optional<report> parse_report(std::string_view line, std::string& error, bool needs_run) {
  if (line.size() > max_report_bytes) {
    error = "message longer than " + std::to_string(max_report_bytes) + " bytes";
    return std::nullopt;
  }
  task::value m = task::value::parse(line, nullptr, false);
  if (m.is_discarded() || !m.is_object()) {
    error = "not a JSON object";
    return std::nullopt;
  }
  std::string type;
  if (!string_field(m, "type", type, error, true)) return std::nullopt;
  static const report_kind kinds[] = {report_kind::hello,  report_kind::progress, report_kind::succeeded,
                                      report_kind::failed, report_kind::achieved, report_kind::lost,
                                      report_kind::value,  report_kind::set,      report_kind::claim,
                                      report_kind::ping};
  report r;
  bool known = false;
  for (auto k : kinds)
    if (to_string(k) == type) r.kind = k, known = true;
  if (!known) {
    error = "unknown type \"" + type.substr(0, 64) + "\"";
    return std::nullopt;
  }
  switch (r.kind) {
    case report_kind::progress:
    case report_kind::succeeded:
    case report_kind::failed:
    case report_kind::achieved:
    case report_kind::lost:
      if (!string_field(m, "run", r.run, error, needs_run)) return std::nullopt;
      break;
    default:
      break;
  }
  switch (r.kind) {
    case report_kind::hello: {
      auto p = m.find("protocol");
      if (p == m.end() || !p->is_number_integer()) {
        error = "hello needs \"protocol\" (a number: 1)";
        return std::nullopt;
      }
      r.protocol = p->get<int>();
      if (!string_field(m, "robot", r.text, error, true) || !string_field(m, "name", r.name, error, false))
        return std::nullopt;
      auto k = m.find("kinds");
      if (k == m.end() || !k->is_array() || k->size() > 10000) {
        error = "hello needs \"kinds\" (a list of behavior names, or [\"*\"])";
        return std::nullopt;
      }
      for (const auto& x : *k)
        if (!x.is_string()) {
          error = "\"kinds\" must hold strings";
          return std::nullopt;
        }
      r.val = *k;
      auto s = m.find("state");
      r.wants_state = s != m.end() && s->is_boolean() && s->get<bool>();
      break;
    }
    case report_kind::progress: {
      auto f = m.find("fraction");
      if (f != m.end()) {
        if (!f->is_number() || !(f->get<double>() >= 0 && f->get<double>() <= 1)) {
          error = "\"fraction\" must be a number from 0 to 1";
          return std::nullopt;
        }
        r.fraction = f->get<double>();
      }
      if (!string_field(m, "note", r.text, error, false)) return std::nullopt;
      break;
    }
    case report_kind::failed:
      if (!string_field(m, "reason", r.text, error, false)) return std::nullopt;
      if (r.text.empty()) r.text = "failed (no reason given)";
      break;
    case report_kind::value: {
      if (!string_field(m, "name", r.text, error, true)) return std::nullopt;
      auto v = m.find("value");
      if (v == m.end()) {
        error = "value needs \"value\"";
        return std::nullopt;
      }
      r.val = *v;
      break;
    }
    case report_kind::set: {
      if (!string_field(m, "predicate", r.text, error, true)) return std::nullopt;
      auto v = m.find("value");
      if (v == m.end() || !v->is_boolean()) {
        error = "set needs \"value\": true or false";
        return std::nullopt;
      }
      r.val = *v;
      break;
    }
    case report_kind::claim:
      if (!string_field(m, "node", r.text, error, true)) return std::nullopt;
      break;
    default:
      break;
  }
  if ((r.kind == report_kind::value || r.kind == report_kind::set) &&
      (r.text.empty() || r.text.rfind("teamtree.", 0) == 0)) {
    error = "a world name may not be empty or start with 'teamtree.'";
    return std::nullopt;
  }
  return r;
}

void apply_report(behavior_context& ctx, const report& r) {
  switch (r.kind) {
    case report_kind::progress:
      ctx.progress(r.fraction < 0 ? 0 : r.fraction, r.text);
      break;
    case report_kind::succeeded:
      apply_effects(ctx.spec(), ctx);
      ctx.succeed();
      break;
    case report_kind::failed:
      ctx.fail(r.text);
      break;
    case report_kind::achieved:
      ctx.achieved(true);
      break;
    case report_kind::lost:
      ctx.achieved(false);
      break;
    case report_kind::value:
      ctx.set_value(r.text, r.val);
      break;
    case report_kind::set:
      ctx.set(r.text, r.val.get<bool>());
      break;
    default:
      break;
  }
}

}  // namespace teamtree::behaviors
