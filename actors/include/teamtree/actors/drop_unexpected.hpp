#pragma once
// The default handler of an actor that other processes can reach (a link, a courier): whatever
// else arrives from the network (another program, a garbled or unregistered type) is logged
// and dropped; it changes nothing.

#include <spdlog/spdlog.h>

#include <caf/all.hpp>
#include <string>

namespace teamtree::actors {

/// Makes `self` log ("<who>: dropped an unexpected message … from …") and drop what no handler
/// of it takes.
inline void drop_unexpected(caf::scheduled_actor* self, const char* who) {
  self->set_default_handler(
      [who](caf::scheduled_actor* a, caf::message_view& x) -> caf::result<caf::message> {
        spdlog::warn("{}: dropped an unexpected message {} from {}", who, to_string(x.content()),
                     a->current_sender() ? to_string(a->current_sender()->address()) : std::string("?"));
        return caf::sec::unexpected_message;
      });
}

}  // namespace teamtree::actors
