#pragma once
// The other forms the API serves a job's snapshots in, made from the legacy VTK files its run
// wrote (common/sim/diagnostics/vtk_writer.cpp): each one as VTK XML PolyData (.vtp), and a ParaView
// collection (.pvd) that ties them into one time series. A .pvd can only hold XML datasets
// (ParaView's collection reader picks a reader by extension, and knows no legacy .vtk), hence
// the .vtp.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ghostflow::server {

// The .vtp of one legacy ASCII POLYDATA file of triangles, with its cell scalars; nullopt when the
// text is not what vtk_writer writes (a file cut short while the run writes it, say).
std::optional<std::string> vtp_from_legacy_vtk(std::string_view vtk);

// <VTKFile type="Collection">: one DataSet per (time, file name), file names relative to the
// .pvd, so that the collection opens from any folder that holds the files beside it.
std::string pvd_collection(const std::vector<std::pair<double, std::string>>& datasets);

}  // namespace ghostflow::server
