#pragma once
// A state as seven numbers in OMPL's SE(3) order, x y z qx qy qz qw: how
// `rsec plan` reads and writes states and how the Python module passes them.
#include <array>
#include <span>
#include <string>

#include "rsec/core/se3_space.h"

namespace rsec::app {

// What is wrong with the numbers as a state (not seven, not finite, a
// quaternion whose norm is not 1 within 1e-3), or empty.
std::string stateValuesProblem(std::span<const double> v);
// The state (quaternion normalised) of numbers without a problem.
State stateFromValues(std::span<const double> v);
std::array<double, 7> valuesOf(const State& s);

}  // namespace rsec::app
