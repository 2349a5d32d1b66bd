#pragma once
// Legacy VTK (ASCII POLYDATA) snapshot of the membrane that ParaView opens directly; carries the
// element area ratio E/E0 as cell data.
#include "sim/types.hpp"

#include <string>

namespace ghostflow::sim {

std::string membrane_vtk(const Positions& x, const std::vector<Triangle>& tris,
                         const std::vector<double>& area_ratio, const std::string& title);

}  // namespace ghostflow::sim
