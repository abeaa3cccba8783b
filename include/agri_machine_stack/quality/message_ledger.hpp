// What a live replay should deliver, from the bag's own index, against what the monitors say
// they have received: the messages lost so far on each topic, while the replay runs, and the
// counts for the report at its end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "agri_machine_stack/quality/trial_report.hpp"

namespace agri_machine_stack {
namespace quality {

class MessageLedger {
 public:
  /// The next message of the bag on `topic` (as the monitors receive it, remaps applied),
  /// with its header stamp in ns. Call in the bag's order.
  void addBagMessage(const std::string& topic, int64_t stamp_ns);

  /// What `monitor` says it has received on `topic`: a count, and the header stamp (ns) of the
  /// newest message. A later report of the same monitor and topic replaces the earlier one.
  void setReceived(const std::string& monitor, const std::string& topic, size_t received,
                   int64_t last_stamp_ns);

  /// Messages on `topic` that the monitor that missed most has lost so far: those the bag holds
  /// up to the newest one it received, less those it received. Messages still on their way
  /// are not counted. Where stamps repeat, the first message with the stamp is taken, so the
  /// figure never exceeds the true loss. 0 for a topic no monitor has reported.
  size_t lostSoFar(const std::string& topic) const;

  /// Per topic of the bag that some monitor subscribes to: the count in the bag and the
  /// fewest any monitor received.
  std::map<std::string, TopicCount> counts() const;

  /// True when every such topic has been received whole by each monitor that reports it.
  bool complete() const;

  size_t inBag(const std::string& topic) const;
  std::vector<std::string> monitors() const;

 private:
  struct BagTopic {
    size_t count = 0;
    std::unordered_map<int64_t, size_t> first_position;  ///< stamp -> first index with it
  };
  struct Received {
    size_t count = 0;
    int64_t last_stamp = 0;
  };
  std::map<std::string, BagTopic> bag_;
  std::map<std::string, std::map<std::string, Received>> received_;  ///< topic -> monitor
};

}  // namespace quality
}  // namespace agri_machine_stack
