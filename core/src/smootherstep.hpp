#pragma once
/// @file smootherstep.hpp
/// (internal to the core: the blends of trajectory.cpp and waypoint_path.cpp; not installed)
/// The smootherstep S(x) = 6x^5 - 15x^4 + 10x^3 on [0, 1], which moves a value from 0 to 1 with zero
/// first and second derivatives at both ends: every blend of a rate (curvature, vertical rate, grade,
/// speed) through S keeps the reference C^2 and its jerk bounded.

namespace auv {

/// S(x).
inline double Smoother(double x) { return x * x * x * (x * (6.0 * x - 15.0) + 10.0); }
/// S'(x) = 30 x^2 (x - 1)^2; its maximum is 1.875 at x = 1/2.
inline double SmootherRate(double x) { return 30.0 * x * x * (x - 1.0) * (x - 1.0); }
/// The integral of S from 0 to x: x^6 - 3x^5 + 2.5x^4; 1/2 at x = 1.
inline double SmootherIntegral(double x) { return x * x * x * x * (x * (x - 3.0) + 2.5); }

}  // namespace auv
