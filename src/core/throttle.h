// At most one event per interval, on a clock the caller reads: a progress line that redraws
// when the work says so would otherwise redraw as fast as the work goes.
#pragma once

namespace fb {

class Throttle {
 public:
  explicit Throttle(double interval_s) : interval_s_(interval_s) {}
  // True for the first event and for one at least an interval after the last that was due.
  bool Due(double now_s) {
    if (any_ && now_s - last_s_ < interval_s_) return false;
    any_ = true;
    last_s_ = now_s;
    return true;
  }

 private:
  double interval_s_;
  double last_s_ = 0.0;
  bool any_ = false;
};

}  // namespace fb
