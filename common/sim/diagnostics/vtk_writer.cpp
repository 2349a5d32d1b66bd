// Legacy ASCII VTK POLYDATA snapshot of the membrane.
#include "sim/diagnostics/vtk_writer.hpp"

#include <charconv>
#include <stdexcept>

namespace ghostflow::sim {

namespace {

// Shortest text that reads back to the same double (full precision, no trailing noise).
void append_double(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

std::string membrane_vtk(const Positions& x, const std::vector<Triangle>& tris,
                         const std::vector<double>& area_ratio, const std::string& title) {
  if (!area_ratio.empty() && area_ratio.size() != tris.size())
    throw std::invalid_argument("membrane_vtk: area_ratio must have one value per triangle");
  // The title is one line of at most 256 characters in the legacy format.
  std::string head = title.substr(0, 255);
  for (char& c : head)
    if (c == '\n' || c == '\r') c = ' ';
  std::string out = "# vtk DataFile Version 3.0\n" + head + "\nASCII\nDATASET POLYDATA\n";
  out += "POINTS " + std::to_string(x.size()) + " double\n";
  for (const Vec3& p : x) {
    append_double(out, p.x());
    out += ' ';
    append_double(out, p.y());
    out += ' ';
    append_double(out, p.z());
    out += '\n';
  }
  out += "POLYGONS " + std::to_string(tris.size()) + ' ' + std::to_string(4 * tris.size()) + '\n';
  for (const Triangle& t : tris)
    out += "3 " + std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) + '\n';
  // No area data (e.g. the initial mesh before a reference exists): geometry only.
  if (area_ratio.empty()) return out;
  out += "CELL_DATA " + std::to_string(tris.size()) + "\nSCALARS area_ratio double 1\nLOOKUP_TABLE default\n";
  for (double v : area_ratio) {
    append_double(out, v);
    out += '\n';
  }
  return out;
}

}  // namespace ghostflow::sim
