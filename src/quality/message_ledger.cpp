#include "agri_machine_stack/quality/message_ledger.hpp"

#include <algorithm>

namespace agri_machine_stack {
namespace quality {

void MessageLedger::addBagMessage(const std::string& topic, int64_t stamp_ns) {
  BagTopic& t = bag_[topic];
  t.first_position.emplace(stamp_ns, t.count);
  ++t.count;
}

void MessageLedger::setReceived(const std::string& monitor, const std::string& topic,
                                size_t received, int64_t last_stamp_ns) {
  received_[topic][monitor] = {received, last_stamp_ns};
}

size_t MessageLedger::lostSoFar(const std::string& topic) const {
  const auto b = bag_.find(topic);
  const auto r = received_.find(topic);
  if (b == bag_.end() || r == received_.end()) return 0;
  size_t worst = 0;
  for (const auto& kv : r->second) {
    const Received& got = kv.second;
    if (got.count == 0) continue;  // nothing yet: the first message may still be on its way
    const auto pos = b->second.first_position.find(got.last_stamp);
    if (pos == b->second.first_position.end()) continue;  // not one of the bag's messages
    const size_t due = pos->second + 1;
    if (due > got.count) worst = std::max(worst, due - got.count);
  }
  return worst;
}

std::map<std::string, TopicCount> MessageLedger::counts() const {
  std::map<std::string, TopicCount> out;
  for (const auto& kv : received_) {
    const auto b = bag_.find(kv.first);
    if (b == bag_.end() || kv.second.empty()) continue;
    size_t fewest = b->second.count;
    for (const auto& m : kv.second) fewest = std::min(fewest, m.second.count);
    out[kv.first] = {b->second.count, fewest};
  }
  return out;
}

bool MessageLedger::complete() const {
  for (const auto& kv : counts()) {
    if (kv.second.received < kv.second.in_bag) return false;
  }
  return true;
}

size_t MessageLedger::inBag(const std::string& topic) const {
  const auto b = bag_.find(topic);
  return b == bag_.end() ? 0 : b->second.count;
}

std::vector<std::string> MessageLedger::monitors() const {
  std::vector<std::string> out;
  for (const auto& t : received_) {
    for (const auto& m : t.second) {
      if (std::find(out.begin(), out.end(), m.first) == out.end()) out.push_back(m.first);
    }
  }
  return out;
}

}  // namespace quality
}  // namespace agri_machine_stack
