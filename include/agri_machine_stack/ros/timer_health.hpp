// Counts timer ticks that came later than one period, for the diagnostics of a node whose
// timer does the work.
#pragma once

#include <ros/timer.h>

namespace agri_machine_stack {
namespace ros_io {

class TimerHealth {
 public:
  explicit TimerHealth(double rate_hz) : period_(1.0 / rate_hz) {}
  void tick(const ros::TimerEvent& e) {
    ++ticks_;
    if (!e.last_real.isZero() && (e.current_real - e.current_expected).toSec() > period_) ++missed_;
  }
  long ticks() const { return ticks_; }
  long missed() const { return missed_; }
  double rate() const { return 1.0 / period_; }

 private:
  double period_;
  long ticks_ = 0;
  long missed_ = 0;
};

}  // namespace ros_io
}  // namespace agri_machine_stack
