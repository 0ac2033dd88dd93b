#include "teamtree/net/transport.hpp"

#include <caf/io/all.hpp>
#include <caf/openssl/all.hpp>

#include "teamtree/actors/deadlines.hpp"
#include "tls_guard.hpp"

namespace teamtree::net {

namespace {

constexpr auto ask_timeout = actors::connect_deadline;  // a question to our own middleman

}  // namespace

std::string peer_verdict(const std::string& addr, std::uint16_t port, const cert_identity& want) {
  if (addr.empty()) return "no direct connection to it, so no TLS certificate to check";
  auto who = detail::authenticated_peer(addr, port);
  if (!who) return "no TLS certificate seen on its connection " + addr + ":" + std::to_string(port);
  if (*who != want)
    return "its TLS certificate is the one of " + who->describe() + ", not of " + want.describe();
  return {};
}

bool uses_tls(const caf::actor_system& sys) {
  return sys.has_openssl_manager();
}

caf::io::middleman_actor connector(caf::actor_system& sys) {
  return uses_tls(sys) ? sys.openssl_manager().actor_handle() : sys.middleman().actor_handle();
}

caf::expected<remote_actor> connect_to(caf::scoped_actor& self, const std::string& host, std::uint16_t port) {
  caf::expected<remote_actor> result{caf::sec::request_timeout};
  self->request(connector(self->system()), actors::connect_deadline, caf::connect_atom::value, host, port)
      .receive(
          [&](const caf::node_id&, caf::strong_actor_ptr& ptr, std::set<std::string>& ifs) {
            result = remote_actor{std::move(ptr), std::move(ifs)};
          },
          [&](caf::error& e) { result = std::move(e); });
  return result;
}

void unpublish(caf::scoped_actor& self, const caf::actor_addr& a, std::uint16_t port,
               std::chrono::milliseconds timeout) {
  self->request(connector(self->system()), timeout, caf::unpublish_atom::value, a, port)
      .receive([] {}, [](caf::error&) {});
}

std::string check_peer(caf::scoped_actor& self, const caf::node_id& node, const cert_identity& want) {
  if (!uses_tls(self->system())) return {};
  std::string why;
  self->request(self->system().middleman().actor_handle(), ask_timeout, caf::get_atom::value, node)
      .receive([&](const caf::node_id&, const std::string& addr,
                   std::uint16_t port) { why = peer_verdict(addr, port, want); },
               [&](caf::error& e) {
                 why = "the middleman did not say where it is (" + self->system().render(e) + ")";
               });
  return why;
}

std::optional<std::string> tls_refusal(std::uint16_t port) {
  return detail::failed_connect(port);
}

}  // namespace teamtree::net
