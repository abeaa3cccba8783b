#include "agri_machine_stack/quality/seeding_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace agri_machine_stack {
namespace quality {

SeedingMonitor::SeedingMonitor(const MonitorConfig& cfg) : cfg_(cfg) {
  if (cfg.rows.empty()) throw QualityError("the seeding monitor needs at least one row");
  for (const auto& r : cfg.rows) {
    if (!(r.nominal_spacing > 0.0)) {
      throw QualityError("row " + std::to_string(r.row) + ": nominal spacing must be > 0 m");
    }
    if (rows_.count(r.row)) throw QualityError("row " + std::to_string(r.row) + " is listed twice");
    rows_[r.row].cfg = r;
  }
  if (cfg.window_spacings < 2) throw QualityError("window_spacings must be >= 2");
}

void SeedingMonitor::reset() {
  for (auto& kv : rows_) {
    Row& r = kv.second;
    r.has_last = false;
    r.last_time = 0.0;
    r.seeds = 0;
    r.excluded = 0;
    r.all.clear();
    r.window.clear();
    r.switches.clear();
  }
  pending_.clear();
  speed_.clear();
}

bool SeedingMonitor::addSpeed(double t, double v, std::string& why) {
  if (!std::isfinite(t) || !std::isfinite(v)) {
    why = "ground speed " + std::to_string(v) + " m/s is not finite";
    return false;
  }
  if (!speed_.empty() && t < speed_.back().t) {
    why = "ground-speed stamp " + std::to_string(t) + " s is older than the last (" +
          std::to_string(speed_.back().t) + " s)";
    return false;
  }
  speed_.push_back({t, std::abs(v)});
  return true;
}

bool SeedingMonitor::addDrop(int row, double t, std::string& why) {
  if (!rows_.count(row)) {
    std::ostringstream s;
    s << "seed drop for unknown row " << row << " (rows:";
    for (const auto& kv : rows_) s << " " << kv.first;
    s << ")";
    why = s.str();
    ++rejected_;
    return false;
  }
  if (!std::isfinite(t)) {
    why = "seed drop with a non-finite sensor time";
    ++rejected_;
    return false;
  }
  pending_.push_back({row, t});
  return true;
}

bool SeedingMonitor::Row::activeAt(double t) const {
  bool on = true;
  for (const auto& sw : switches) {
    if (sw.first > t) break;
    on = sw.second;
  }
  return on;
}

bool SeedingMonitor::Row::offBetween(double t0, double t1) const {
  if (!activeAt(t0)) return true;
  for (const auto& sw : switches)
    if (sw.first > t0 && sw.first <= t1 && !sw.second) return true;
  return false;
}

bool SeedingMonitor::setRowActive(int row, double t, bool active, std::string& why) {
  auto it = rows_.find(row);
  if (it == rows_.end()) {
    why = "section switch for row " + std::to_string(row) + ", which is not configured";
    return false;
  }
  if (!std::isfinite(t)) {
    why = "section switch for row " + std::to_string(row) + " at a non-finite time";
    return false;
  }
  auto& sw = it->second.switches;
  if (!sw.empty() && t < sw.back().first) {
    why = "section switch for row " + std::to_string(row) + " at " + std::to_string(t) +
          " s, before its last one";
    return false;
  }
  if (sw.empty() ? !active : sw.back().second != active) sw.emplace_back(t, active);
  return true;
}

double SeedingMonitor::distanceSince(double t0, double t1, bool& stopped) const {
  return distanceBetween(speed_, t0, t1, cfg_.stop_speed, stopped);
}

std::vector<MeasuredSpacing> SeedingMonitor::process(double now, bool flush,
                                                     std::vector<std::string>& rejected) {
  std::vector<MeasuredSpacing> out;
  if (speed_.empty()) return out;  // wait for ground speed
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const Drop& a, const Drop& b) { return a.t < b.t; });
  double limit = flush ? 1e300 : now - cfg_.reorder_window;
  if (!flush) {
    const double fresh = now - cfg_.input_timeout;
    if (speed_.back().t >= fresh) limit = std::min(limit, speed_.back().t);
  }
  size_t used = 0;
  for (; used < pending_.size() && pending_[used].t <= limit; ++used) {
    const Drop d = pending_[used];
    Row& r = rows_[d.row];
    if (r.has_last && d.t < r.last_time) {
      std::ostringstream s;
      s << "row " << d.row << ": drop at " << d.t << " s arrived after the row's drop at "
        << r.last_time << " s had been processed (out of order)";
      rejected.push_back(s.str());
      ++rejected_;
      continue;
    }
    if (r.has_last && d.t - r.last_time < cfg_.debounce) {
      std::ostringstream s;
      s << "row " << d.row << ": drop at " << d.t << " s within the " << cfg_.debounce
        << " s debounce of the previous one (sensor bounce)";
      rejected.push_back(s.str());
      ++rejected_;
      continue;
    }
    ++r.seeds;
    if (r.has_last) {
      bool stopped = false;
      const double x = distanceSince(r.last_time, d.t, stopped);
      if (stopped || r.offBetween(r.last_time, d.t)) {
        ++r.excluded;
      } else {
        r.all.push_back(x);
        r.window.push_back(x);
        while (r.window.size() > cfg_.window_spacings) r.window.pop_front();
        out.push_back({d.row, d.t, x});
      }
    }
    r.has_last = true;
    r.last_time = d.t;
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(used));
  // Keep the speed history back to the oldest time still needed, and for a while before now:
  // a row's first drop may still be on its way (a fast replay), and its spacing needs the
  // speed from its own time.
  double oldest = now - (cfg_.reorder_window + cfg_.input_timeout);
  for (const auto& kv : rows_) {
    if (kv.second.has_last) oldest = std::min(oldest, kv.second.last_time);
  }
  for (const auto& d : pending_) oldest = std::min(oldest, d.t);
  for (auto& kv : rows_) {  // keep the last switch before the oldest time, and the later ones
    auto& sw = kv.second.switches;
    size_t n = 0;
    while (n + 1 < sw.size() && sw[n + 1].first < oldest) ++n;
    sw.erase(sw.begin(), sw.begin() + static_cast<long>(n));
  }
  size_t drop = 0;
  while (drop + 2 < speed_.size() && speed_[drop + 1].t < oldest) ++drop;
  speed_.erase(speed_.begin(), speed_.begin() + static_cast<long>(drop));
  return out;
}

std::vector<RowStatus> SeedingMonitor::status(double now) const {
  std::vector<RowStatus> out;
  for (const auto& kv : rows_) {
    const Row& r = kv.second;
    RowStatus s;
    s.config = r.cfg;
    s.seeds = r.seeds;
    s.window = spacingIndices(std::vector<double>(r.window.begin(), r.window.end()),
                              r.cfg.nominal_spacing);
    s.cumulative = spacingIndices(r.all, r.cfg.nominal_spacing, r.excluded);
    s.active = r.activeAt(now);
    double from = r.has_last ? r.last_time : (speed_.empty() ? now : speed_.front().t);
    if (!r.switches.empty() && r.switches.back().second)
      from = std::max(from, r.switches.back().first);
    if (s.active && !speed_.empty() && now > from) {
      bool stopped = false;
      s.distance_since_seed = distanceSince(from, now, stopped);
    }
    s.blocked = s.active && s.distance_since_seed > cfg_.blocked_distance;
    out.push_back(s);
  }
  return out;
}

SpacingIndices SeedingMonitor::windowAll() const {
  // Indices are shares, so rows of different Xr are pooled as multiples of their own Xr.
  std::vector<double> u;
  for (const auto& kv : rows_) {
    for (double x : kv.second.window) u.push_back(x / kv.second.cfg.nominal_spacing);
  }
  SpacingIndices r = spacingIndices(u, 1.0);
  r.mean = r.sd = 0.0;  // not meaningful across crops
  return r;
}

SpacingIndices SeedingMonitor::cumulativeAll() const {
  std::vector<double> u;
  size_t excluded = 0;
  for (const auto& kv : rows_) {
    for (double x : kv.second.all) u.push_back(x / kv.second.cfg.nominal_spacing);
    excluded += kv.second.excluded;
  }
  SpacingIndices r = spacingIndices(u, 1.0, excluded);
  r.mean = r.sd = 0.0;
  return r;
}

}  // namespace quality
}  // namespace agri_machine_stack
