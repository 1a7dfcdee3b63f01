// done_requests.h: the saves and loads the control service has done (control_service.h),
// remembered with their replies by who asked (the sender's participant, the client id, the
// request id), so that a repeated request is answered again instead of done again. A client
// repeats a request until its reply comes, because the server's reply writer in the client's
// partition opens with the first request and a reply written before it matches is lost (on a
// secured domain the match waits for a key exchange, so the first reply is lost most often): a
// repeated save would otherwise be refused (its file exists by then) and a repeated load would
// undo what was learned since the first. The last kRemembered are kept; used on the control
// listener's thread only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "common/dds_identity.h"

namespace vbrl {

class DoneRequests {
 public:
  static constexpr std::size_t kRemembered = 64;
  struct Key {
    dds::ParticipantKey sender{};
    std::string client_id;
    std::uint64_t request_id = 0;
    bool operator==(const Key&) const = default;
  };
  struct Reply {
    bool ok = false;
    std::string error;  // why it failed, when !ok
    std::string json;   // the reply's document
  };

  // The reply given to the request `key` names, or nullptr when it was not done (or is forgotten).
  const Reply* find(const Key& key) const {
    for (const auto& [done, reply] : done_) {
      if (done == key) return &reply;
    }
    return nullptr;
  }
  void remember(Key key, Reply reply) {
    if (done_.size() == kRemembered) done_.pop_front();
    done_.emplace_back(std::move(key), std::move(reply));
  }

 private:
  std::deque<std::pair<Key, Reply>> done_;  // oldest first
};

}  // namespace vbrl
