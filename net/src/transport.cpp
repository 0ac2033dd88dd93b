#include "teamtree/net/transport.hpp"

#include <caf/io/all.hpp>
#include <caf/openssl/all.hpp>

#include "tls_guard.hpp"

namespace teamtree::net {

namespace {

constexpr auto ask_timeout = std::chrono::seconds(2);

std::string verdict(const std::string& addr, std::uint16_t port, const cert_identity& want) {
  if (addr.empty()) return "no direct connection to it, so no TLS certificate to check";
  auto who = detail::authenticated_peer(addr, port);
  if (!who) return "no TLS certificate seen on its connection " + addr + ":" + std::to_string(port);
  if (*who != want) return "its TLS certificate is the one of " + who->describe() + ", not of " + want.describe();
  return {};
}

}  // namespace

bool uses_tls(const caf::actor_system& sys) { return sys.has_openssl_manager(); }

caf::io::middleman_actor connector(caf::actor_system& sys) {
  return uses_tls(sys) ? sys.openssl_manager().actor_handle() : sys.middleman().actor_handle();
}

caf::expected<std::uint16_t> publish(const caf::actor& a, std::uint16_t port, const std::string& host) {
  if (uses_tls(a.home_system())) return caf::openssl::publish(a, port, host.c_str(), true);
  return a.home_system().middleman().publish(a, port, host.c_str(), true);
}

void unpublish(caf::scoped_actor& self, const caf::actor& a, std::uint16_t port, std::chrono::milliseconds timeout) {
  self->request(connector(self->system()), timeout, caf::unpublish_atom::value, a.address(), port)
      .receive([] {}, [](caf::error&) {});
}

void check_peer(caf::event_based_actor* self, const caf::node_id& node, const cert_identity& want,
                std::function<void(const std::string&)> done) {
  if (!uses_tls(self->system())) return done({});
  self->request(self->system().middleman().actor_handle(), ask_timeout, caf::get_atom::value, node)
      .then([=](const caf::node_id&, const std::string& addr, std::uint16_t port) { done(verdict(addr, port, want)); },
            [=](caf::error& e) { done("the middleman did not say where it is (" + self->system().render(e) + ")"); });
}

std::string check_peer(caf::scoped_actor& self, const caf::node_id& node, const cert_identity& want) {
  if (!uses_tls(self->system())) return {};
  std::string why;
  self->request(self->system().middleman().actor_handle(), ask_timeout, caf::get_atom::value, node)
      .receive([&](const caf::node_id&, const std::string& addr, std::uint16_t port) { why = verdict(addr, port, want); },
               [&](caf::error& e) { why = "the middleman did not say where it is (" + self->system().render(e) + ")"; });
  return why;
}

std::optional<std::string> tls_refusal(std::uint16_t port) { return detail::failed_connect(port); }

}  // namespace teamtree::net
