// SI inside; these constants convert at the edges only: value_si = value_in_unit * unit.
// Example: double radius_m = config_mm * units::mm;
#pragma once

#include <numbers>

namespace graintwin::units {

inline constexpr double m = 1.0;
inline constexpr double mm = 1e-3;
inline constexpr double um = 1e-6;
inline constexpr double s = 1.0;
inline constexpr double ms = 1e-3;
inline constexpr double us = 1e-6;
inline constexpr double kg = 1.0;
inline constexpr double g = 1e-3;
inline constexpr double N = 1.0;
inline constexpr double kN = 1e3;
inline constexpr double lbf = 4.4482216152605;  // N per pound-force (exact by definition)
inline constexpr double kPa = 1e3;
inline constexpr double MPa = 1e6;
inline constexpr double GPa = 1e9;
inline constexpr double deg = std::numbers::pi / 180.0;
inline constexpr double rpm = 2.0 * std::numbers::pi / 60.0;  // rad/s per revolution/minute

inline constexpr double standard_gravity = 9.80665;  // m/s^2

}  // namespace graintwin::units
