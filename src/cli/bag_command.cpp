// `agri bag import` (CSV field logs -> a bag in the documented layout) and `agri bag sample`
// (a reproducible trial bag made with the planter model).
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/Range.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/Float64.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <random>

#include "agri_machine_stack/SeedDrop.h"
#include "agri_machine_stack/cli/commands.hpp"
#include "agri_machine_stack/io/csv_table.hpp"
#include "agri_machine_stack/io/package_paths.hpp"
#include "agri_machine_stack/machine/machine_description.hpp"
#include "agri_machine_stack/planter/row_unit_simulator.hpp"
#include "agri_machine_stack/ros/quality_ros_converter.hpp"

namespace agri_machine_stack {
namespace cli {
namespace {

ros::Time stampOf(double t, const std::string& where) {
  if (!(t >= 0.0) || !std::isfinite(t))
    throw io::CsvError(where + ": time " + std::to_string(t) + " s must be >= 0");
  return ros::Time(t);
}

std::string at(const io::CsvTable& t, size_t i) {
  return t.source + ":" + std::to_string(t.lines[i]);
}

nav_msgs::Odometry odometry(const ros::Time& s, double x, double y, double yaw, double v) {
  nav_msgs::Odometry o;
  o.header.stamp = s;
  o.header.frame_id = "odom";
  o.child_frame_id = "implement";
  o.pose.pose.position.x = x;
  o.pose.pose.position.y = y;
  o.pose.pose.orientation.z = std::sin(yaw / 2);
  o.pose.pose.orientation.w = std::cos(yaw / 2);
  o.twist.twist.linear.x = v;
  return o;
}

geometry_msgs::TwistStamped groundSpeed(const ros::Time& s, double v) {
  geometry_msgs::TwistStamped g;
  g.header.stamp = s;
  g.header.frame_id = "implement";
  g.twist.linear.x = v;
  return g;
}

sensor_msgs::PointCloud2 profileCloud(const ros::Time& s, const std::vector<double>& y,
                                      const std::vector<double>& z) {
  sensor_msgs::PointCloud2 c;
  c.header.stamp = s;
  c.header.frame_id = "profilometer";
  sensor_msgs::PointCloud2Modifier mod(c);
  mod.setPointCloud2FieldsByString(1, "xyz");
  mod.resize(y.size());
  sensor_msgs::PointCloud2Iterator<float> ix(c, "x"), iy(c, "y"), iz(c, "z");
  for (size_t i = 0; i < y.size(); ++i, ++ix, ++iy, ++iz) {
    *ix = 0.0f;
    *iy = static_cast<float>(y[i]);
    *iz = static_cast<float>(z[i]);
  }
  return c;
}

sensor_msgs::Range depthReading(const ros::Time& s, double d) {
  sensor_msgs::Range r;
  r.header.stamp = s;
  r.header.frame_id = "depth_probe";
  r.radiation_type = sensor_msgs::Range::INFRARED;
  r.min_range = 0.0f;
  r.max_range = 1.0f;
  r.range = static_cast<float>(d);
  return r;
}

agri_machine_stack::SeedDrop seedDrop(double sensor_t, double land_t, int row, bool valid,
                                      const Eigen::Vector3d& p) {
  return agri_machine_stack::ros_wrappers::toSeedDrop(row, sensor_t, p, ros::Time(land_t), "odom",
                                                      valid);
}

/// Messages kept and written in stamp order at the end, as `rosbag record` stores what it
/// receives. A bag written topic by topic makes every reader that follows time (rosbag::View)
/// jump between chunks and read each one again and again.
class OrderedBagWriter {
 public:
  explicit OrderedBagWriter(rosbag::Bag& bag) : bag_(bag) {}
  template <class M>
  void write(const std::string& topic, const ros::Time& t, const M& m) {
    items_.push_back({t, [this, topic, t, m]() { bag_.write(topic, t, m); }});
  }
  void flush() {
    std::stable_sort(items_.begin(), items_.end(),
                     [](const Item& a, const Item& b) { return a.first < b.first; });
    for (const auto& i : items_) i.second();
    items_.clear();
  }

 private:
  using Item = std::pair<ros::Time, std::function<void()>>;
  rosbag::Bag& bag_;
  std::vector<Item> items_;
};

struct ImportOptions {
  std::string out, gnss, seeds, depth, profiles;
  double offset = 0.0;
};

void runImport(const ImportOptions& o) {
  if (o.gnss.empty() && o.seeds.empty() && o.depth.empty() && o.profiles.empty()) {
    throw io::CsvError("give at least one of --gnss, --seeds, --depth, --profiles");
  }
  rosbag::Bag bag(o.out, rosbag::bagmode::Write);
  OrderedBagWriter out(bag);
  size_t n = 0;
  if (!o.gnss.empty()) {
    const auto t = io::readCsv(o.gnss);
    const auto time = t.numbers("time");
    const auto speed = t.numbers("speed");
    const bool xy = t.hasColumn("x") && t.hasColumn("y");
    const bool ll = t.hasColumn("lat") && t.hasColumn("lon");
    if (!xy && !ll) throw io::CsvError(o.gnss + ": needs columns x,y or lat,lon");
    const auto a = t.numbers(xy ? "x" : "lat"), b = t.numbers(xy ? "y" : "lon");
    std::vector<double> heading;
    if (t.hasColumn("heading")) heading = t.numbers("heading");
    for (size_t i = 0; i < time.size(); ++i) {
      const ros::Time s = stampOf(time[i] + o.offset, at(t, i));
      out.write("/ground_speed", s, groundSpeed(s, speed[i]));
      if (xy) {
        double yaw = heading.empty() ? 0.0 : heading[i];
        if (heading.empty() && i + 1 < time.size())
          yaw = std::atan2(b[i + 1] - b[i], a[i + 1] - a[i]);
        out.write("/implement/odom", s, odometry(s, a[i], b[i], yaw, speed[i]));
      } else {
        sensor_msgs::NavSatFix f;
        f.header.stamp = s;
        f.header.frame_id = "gnss_antenna";
        f.latitude = a[i];
        f.longitude = b[i];
        out.write("/fix", s, f);
        if (!heading.empty()) {
          std_msgs::Float64 h;
          h.data = heading[i];
          out.write("/heading", s, h);
        }
      }
      n += 2;
    }
  }
  if (!o.seeds.empty()) {
    const auto t = io::readCsv(o.seeds);
    const auto time = t.numbers("time");
    const auto row = t.numbers("row");
    for (size_t i = 0; i < time.size(); ++i) {
      if (row[i] < 1 || row[i] > 1000 || row[i] != std::floor(row[i])) {
        throw io::CsvError(at(t, i) + ": row " + std::to_string(row[i]) +
                           " must be a whole number from 1 to 1000");
      }
      const ros::Time s = stampOf(time[i] + o.offset, at(t, i));
      out.write(
          "/seed_drops", s,
          seedDrop(s.toSec(), s.toSec(), static_cast<int>(row[i]), false, Eigen::Vector3d::Zero()));
      ++n;
    }
  }
  if (!o.depth.empty()) {
    const auto t = io::readCsv(o.depth);
    const auto time = t.numbers("time");
    const auto d = t.numbers("depth_m");
    for (size_t i = 0; i < time.size(); ++i) {
      const ros::Time s = stampOf(time[i] + o.offset, at(t, i));
      out.write("/seedbed/tillage_depth", s, depthReading(s, d[i]));
      ++n;
    }
  }
  if (!o.profiles.empty()) {
    const auto t = io::readCsv(o.profiles);
    const auto time = t.numbers("time"), y = t.numbers("y_m"), z = t.numbers("z_m");
    const size_t c = t.column("line");
    std::map<std::string, std::pair<double, std::pair<std::vector<double>, std::vector<double>>>>
        lines;
    for (size_t i = 0; i < time.size(); ++i) {
      auto& l = lines[t.rows[i][c]];
      if (l.second.first.empty()) l.first = time[i] + o.offset;
      l.second.first.push_back(y[i]);
      l.second.second.push_back(z[i]);
    }
    for (const auto& kv : lines) {
      const ros::Time s = stampOf(kv.second.first, o.profiles + " line " + kv.first);
      out.write("/seedbed/profile_cloud", s,
                profileCloud(s, kv.second.second.first, kv.second.second.second));
      ++n;
    }
  }
  out.flush();
  bag.close();
  std::cout << "wrote " << o.out << " (" << n << " messages)\n";
}

struct SampleOptions {
  std::string out, urdf;
  long seed = 1;
  double speed = 2.0, length = 40.0;
  double duration = 0.0;  ///< s driven; > 0: sets the length (speed x duration)
};

void runSample(SampleOptions o) {
  if (o.duration != 0.0) {
    if (!(o.duration > 0) || !std::isfinite(o.duration)) {
      throw std::runtime_error("--duration " + std::to_string(o.duration) + ": must be > 0 s");
    }
    o.length = o.speed * o.duration;
  }
  // Bounded, so that a slip of the finger cannot write a bag until the disk is full.
  if (!(o.speed >= 0.01 && o.speed <= 20.0))
    throw std::runtime_error("--speed " + std::to_string(o.speed) + ": must be 0.01 to 20 m/s");
  if (!(o.length > 0 && o.length <= 1e6))
    throw std::runtime_error("--length " + std::to_string(o.length) +
                             ": must be > 0 and at most 1e6 m");
  if (o.seed < 0) throw std::runtime_error("--seed " + std::to_string(o.seed) + ": must be >= 0");
  const auto impl = machine::loadImplementFile(o.urdf);
  if (impl.row_units.empty()) throw machine::UrdfError(o.urdf + ": no row units (seed_<n> links)");
  std::vector<planter::RowUnitSimulator> rows;
  for (const auto& r : impl.row_units) {
    planter::RowUnitConfig c;
    c.row = r.row;
    c.crop = r.crop;
    c.spacing = r.crop == "corn" ? 0.10 : 0.08;  // config/planter_settings.yaml
    c.cells = planter::defaultCells(r.crop);
    c.disc_radius = planter::defaultDiscRadius(r.crop);
    c.calibration = planter::defaultSingulation(r.crop);
    rows.emplace_back(c, static_cast<uint64_t>(o.seed));
  }
  std::mt19937_64 rng(static_cast<uint64_t>(o.seed));
  std::normal_distribution<double> depth_noise(0.0, 0.003), surface(0.0, 0.008);
  rosbag::Bag bag(o.out, rosbag::bagmode::Write);
  const double t0 = 100.0, dt = 0.05;
  const double drive = o.length / o.speed;
  // Standing 1 s, driving, a 2 s stop half way, driving, standing 3 s at the end.
  auto speedAt = [&](double t) {
    if (t < 1.0) return 0.0;
    if (t >= 1.0 + drive / 2 && t < 3.0 + drive / 2) return 0.0;
    if (t >= 3.0 + drive) return 0.0;
    return o.speed;
  };
  const double end = 6.0 + drive;
  double x = 0.0;
  std::vector<agri_machine_stack::SeedDrop> drops;  // made, not yet landed
  size_t written = 0;
  for (double t = 0.0; t <= end + 1e-9; t += dt) {
    const double v = speedAt(t);
    if (t > 0.0) x += v * dt;
    const ros::Time s(t0 + t);
    bag.write("/implement/odom", s, odometry(s, x, 0.0, 0.0, v));
    for (size_t k = 0; k < rows.size(); ++k) {
      const Eigen::Vector3d seed_point =
          Eigen::Vector3d(x, 0, 0) + impl.row_units[k].implement_to_seed.translation();
      for (const auto& e : rows[k].advance(t0 + t, seed_point)) {
        drops.push_back(seedDrop(e.sensor_time, e.land_time, e.row, true, e.position));
      }
    }
    // The drops that have landed by now, in stamp order, as a recorder would store them.
    std::stable_sort(drops.begin(), drops.end(),
                     [](const auto& a, const auto& b) { return a.header.stamp < b.header.stamp; });
    size_t landed = 0;
    while (landed < drops.size() && drops[landed].header.stamp <= s) ++landed;
    for (size_t k = 0; k < landed; ++k) bag.write("/seed_drops", drops[k].header.stamp, drops[k]);
    written += landed;
    drops.erase(drops.begin(), drops.begin() + static_cast<long>(landed));
    const int step = static_cast<int>(std::lround(t / dt));
    if (step % 20 == 0 && v > 0)
      bag.write("/seedbed/tillage_depth", s, depthReading(s, 0.045 + depth_noise(rng)));
    if (step % 100 == 50) {
      std::vector<double> y, z;
      for (int i = 0; i <= 40; ++i) {
        y.push_back(-1.25 + 2.5 * i / 40.0);
        z.push_back(surface(rng));
      }
      bag.write("/seedbed/profile_cloud", s, profileCloud(s, y, z));
    }
  }
  for (const auto& d : drops) bag.write("/seed_drops", d.header.stamp, d);
  written += drops.size();
  bag.close();
  std::cout << "wrote " << o.out << ": " << written << " seed drops on " << rows.size() << " rows, "
            << o.length << " m at " << o.speed << " m/s, seed " << o.seed << "\n";
}

}  // namespace

void addBagCommands(CLI::App& app) {
  CLI::App* bag = app.add_subcommand("bag", "field-trial bags");
  bag->require_subcommand(1);
  auto i = std::make_shared<ImportOptions>();
  CLI::App* im = bag->add_subcommand(
      "import", "CSV field logs -> a bag (docs/quality_and_planter.md: Field-trial bag layout)");
  im->add_option("--out", i->out, "output bag")->required();
  im->add_option("--gnss", i->gnss, "CSV: time, x,y or lat,lon, speed[, heading]")
      ->check(CLI::ExistingFile);
  im->add_option("--seeds", i->seeds, "CSV: time, row (seed-tube sensor times)")
      ->check(CLI::ExistingFile);
  im->add_option("--depth", i->depth, "CSV: time, depth_m")->check(CLI::ExistingFile);
  im->add_option("--profiles", i->profiles, "CSV: time, line, y_m, z_m")->check(CLI::ExistingFile);
  im->add_option("--time-offset", i->offset, "s added to every time (e.g. an epoch)");
  im->callback([i]() { runImport(*i); });
  auto s = std::make_shared<SampleOptions>();
  s->urdf = io::packageShareDir() + "/urdf/plant.urdf";
  CLI::App* sa =
      bag->add_subcommand("sample", "a reproducible trial bag made with the planter model");
  sa->add_option("--out", s->out, "output bag")->required();
  sa->add_option("--seed", s->seed, "RNG seed (default 1)");
  sa->add_option("--speed", s->speed, "m/s (default 2.0)");
  sa->add_option("--length", s->length, "m driven (default 40)");
  sa->add_option("--duration", s->duration,
                 "s driven instead of --length (a trial of that length at --speed)");
  sa->add_option("--urdf", s->urdf, "planter URDF (default urdf/plant.urdf)");
  sa->callback([s]() { runSample(*s); });
  addBagReportCommand(*bag);
}

}  // namespace cli
}  // namespace agri_machine_stack
