#include "agri_machine_stack/ros/trial_bag.hpp"

#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace agri_machine_stack {
namespace ros_wrappers {

const std::map<std::string, std::string>& trialBagTopics() {
  static const std::map<std::string, std::string> topics = {
      {"/seed_drops", "agri_machine_stack/SeedDrop"},
      {"/implement/odom", "nav_msgs/Odometry"},
      {"/ground_speed", "geometry_msgs/TwistStamped"},
      {"/seedbed/profile_cloud", "sensor_msgs/PointCloud2"},
      {"/soil/profile", "sensor_msgs/PointCloud2"},
      {"/seedbed/tillage_depth", "sensor_msgs/Range"},
      {"/seedbed/straw", "agri_machine_stack/StrawCounts"},
      {"/soil/straw", "agri_machine_stack/StrawCounts"}};
  return topics;
}

std::map<std::string, std::string> parseRemaps(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    const auto at = word.find(":=");
    if (at == std::string::npos || at == 0 || at + 2 == word.size()) {
      throw std::invalid_argument("\"" + word + "\" is not a remap (from:=to)");
    }
    out[word.substr(0, at)] = word.substr(at + 2);
  }
  return out;
}

TrialBagIndex indexTrialBag(const std::string& path,
                            const std::map<std::string, std::string>& remaps,
                            quality::MessageLedger& ledger) {
  TrialBagIndex index;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(path + ": no such file");
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    // Only connections of the right type: a topic recorded with another type is the report's
    // type warning, not a loss.
    rosbag::View view(bag, [](const rosbag::ConnectionInfo* c) {
      const auto it = trialBagTopics().find(c->topic);
      return it != trialBagTopics().end() && c->datatype == it->second;
    });
    std::vector<uint8_t> buffer;
    for (const rosbag::MessageInstance& m : view) {
      // Every layout type begins with a std_msgs/Header: seq, stamp.sec, stamp.nsec.
      buffer.resize(m.size());
      ros::serialization::OStream out(buffer.data(), static_cast<uint32_t>(buffer.size()));
      m.write(out);
      if (buffer.size() < 12) {
        throw std::runtime_error(path + ": a message on " + m.getTopic() + " has no header");
      }
      uint32_t sec = 0, nsec = 0;
      std::memcpy(&sec, buffer.data() + 4, 4);
      std::memcpy(&nsec, buffer.data() + 8, 4);
      const auto r = remaps.find(m.getTopic());
      ledger.addBagMessage(r == remaps.end() ? m.getTopic() : r->second,
                           static_cast<int64_t>(sec) * 1000000000 + nsec);
      const double t = m.getTime().toSec();
      if (index.messages == 0) index.start = t;
      index.end = t;
      ++index.messages;
    }
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": cannot be read to the end (" + e.what() + ")");
  }
  return index;
}

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
