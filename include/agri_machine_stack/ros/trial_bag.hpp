// The field-trial bag layout (docs/quality_and_planter.md, "Field-trial bag layout") and the
// index of a bag's messages that field_trial_report_node sets against the monitors' counts.
#pragma once

#include <map>
#include <string>

#include "agri_machine_stack/quality/message_ledger.hpp"

namespace agri_machine_stack {
namespace ros_wrappers {

/// Topic -> message type of every topic the report reads, soil-bin bags' topics included.
const std::map<std::string, std::string>& trialBagTopics();

/// "from:=to from:=to" (rosbag play's remap arguments) as a map; throws std::invalid_argument
/// naming the word that is not a remap.
std::map<std::string, std::string> parseRemaps(const std::string& text);

struct TrialBagIndex {
  double start = 0.0, end = 0.0;  ///< s, bag (record) time of the first and last message read
  size_t messages = 0;            ///< messages of the layout's topics, with their right types
};

/// Every message of the layout's topics (of the layout's type; the others are left out) into
/// ledger, under its remapped name. Throws std::runtime_error naming the bag when it cannot be
/// read to the end.
TrialBagIndex indexTrialBag(const std::string& path,
                            const std::map<std::string, std::string>& remaps,
                            quality::MessageLedger& ledger);

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
