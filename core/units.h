#pragma once
/// Unit conversion factors, the one place they are defined. Quantities are stored in SI
/// (m, s, rad); multiply by a factor named kXPerY to turn a value in Y into X, e.g.
/// `error_m * kMmPerM` is millimetres and `angle_deg * kRadPerDeg` radians.
#include <numbers>

namespace camstick::units {

inline constexpr double kMmPerM = 1000.0;                    ///< mm per m
inline constexpr double kMsPerS = 1000.0;                    ///< ms per s
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;  ///< deg per rad
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;  ///< rad per deg

}  // namespace camstick::units
