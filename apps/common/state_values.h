#pragma once
// A state as seven numbers in OMPL's SE(3) order, x y z qx qy qz qw: how
// `rsec plan` reads and writes states and how the Python module passes them.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "rsec/core/space/joint_space.h"
#include "rsec/core/space/se3_space.h"

namespace rsec::app {

// What is wrong with the numbers as a state (not seven, not finite, a
// quaternion whose norm is not 1 within 1e-3), or empty.
std::string stateValuesProblem(std::span<const double> v);
// The state (quaternion normalised) of numbers without a problem.
State stateFromValues(std::span<const double> v);
std::array<double, 7> valuesOf(const State& s);

// A robot's state as its joint values, in the order of the space's joints.
// How many numbers a state of the space is (7 for SE(3)).
inline std::size_t valueCount(const SE3Space&) { return 7; }
inline std::size_t valueCount(const JointSpace& j) { return static_cast<std::size_t>(j.dimension()); }
// Empty when the numbers are the space's joint count and finite; what is wrong otherwise.
std::string jointValuesProblem(std::span<const double> v, const JointSpace& j);
JointState jointStateFromValues(std::span<const double> v);
std::vector<double> valuesOf(const JointState& q);

}  // namespace rsec::app
