#pragma once
// Basic geometric types shared by the whole engine.
#include <Eigen/Dense>
#include <array>
#include <vector>

namespace ghostflow::sim {

using Vec3 = Eigen::Vector3d;
using Positions = std::vector<Vec3>;
using Triangle = std::array<int, 3>;

}  // namespace ghostflow::sim
