// A sampled signal: value against time, SI units.
#pragma once

#include <string>
#include <vector>

namespace graintwin {

struct TimeSeries {
  std::string name;           // observable key, e.g. "force_time" or "wall.platform.force_z"
  std::string unit;           // SI unit of `value`, e.g. "N"
  std::vector<double> time;   // s, strictly increasing
  std::vector<double> value;  // in `unit`, same length as `time`

  size_t size() const { return time.size(); }
  bool empty() const { return time.empty(); }
  void push(double t, double v) {
    time.push_back(t);
    value.push_back(v);
  }
};

}  // namespace graintwin
