#include "teamtree/net/run_view.hpp"

namespace teamtree::net {

std::vector<view::trace_node> view_nodes(const task::task_tree& tree) {
  std::vector<view::trace_node> out;
  for (const auto& n : tree.nodes())
    out.push_back({n.id, n.label(), std::string(task::json_name(n.kind)),
                   std::string(task::to_string(n.collab)), n.parent, n.is_leaf() ? n.behavior.duration : 0});
  return out;
}

run_view::run_view(const task::task_tree& tree, std::vector<std::string> team)
    : robots_(team.size()),
      nodes_(tree.size()),
      feed_(std::make_shared<view::view_feed>(
          view::team_view(tree.name(), view_nodes(tree), std::move(team)))) {}

void run_view::pull(actors::run_env& env, view::team_view& v) {
  // A browser's frame carries what happened since its last: a big backlog comes in parts.
  constexpr std::size_t max_pull = 20'000;
  auto events = env.log().since(next_, max_pull);
  next_ += events.size();
  for (const auto& e : events) v.apply(e.t, e.robot, e.node, e.event, e.detail);
  if (const auto& board = env.levels())
    for (std::size_t r = 0; r < robots_; ++r)
      for (std::size_t n = 0; n < nodes_; ++n)
        v.set_level(static_cast<int>(r), static_cast<int>(n),
                    board->get(static_cast<int>(r), static_cast<int>(n)));
  if (!v.ended()) v.set_time(env.now());
}

void run_view::watch(actors::run_env* env) {
  if (env) {
    env->attach_levels(std::make_shared<actors::level_board>(robots_, nodes_));
    env_ = env;
    feed_->set_puller([this, env](view::team_view& v) { pull(*env, v); });
    return;
  }
  if (!env_) return;
  feed_->update([this](view::team_view& v) {
    // Every actor has stopped: what they recorded is all there is.
    for (std::size_t before = next_ - 1; before != next_;) {
      before = next_;
      pull(*env_, v);
    }
  });
  feed_->set_puller(nullptr);
  env_ = nullptr;
}

void run_view::set_report(nlohmann::json report) {
  feed_->update([&](view::team_view& v) { v.set_report(std::move(report)); });
}

}  // namespace teamtree::net
