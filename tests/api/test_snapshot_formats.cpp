// The .vtp and .pvd forms of a job's snapshots, from the legacy file the engine writes.
#include "api/snapshot_formats.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace ghostflow::server;

namespace {

// What common/sim/diagnostics/vtk_writer.cpp writes for two triangles.
const std::string two_triangles =
    "# vtk DataFile Version 3.0\nghostflow membrane t=0.5\nASCII\nDATASET POLYDATA\nPOINTS 4 double\n"
    "0 0 0\n1 0 0\n0 1 0\n1 1 0.5\nPOLYGONS 2 8\n3 0 1 2\n3 1 3 2\n"
    "CELL_DATA 2\nSCALARS area_ratio double 1\nLOOKUP_TABLE default\n1.01\n0.99\n";

// Runs python3's XML parser (Debian's python3) on `xml`; returns what `script` prints of its root
// `r`, or "" when the text is not well-formed XML.
std::string python_xml(const std::string& xml, const std::string& script) {
  const auto file = std::filesystem::temp_directory_path() / ("gf_xml_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << xml;
  const std::string command = "python3 -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); " +
                              script + "\" " + file.string() + " 2>/dev/null";
  std::string out;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buf[4096];
    while (const auto n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    ::pclose(p);
  }
  std::filesystem::remove(file);
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

}  // namespace

TEST_CASE("a legacy triangle mesh becomes well-formed VTK XML PolyData with the same numbers", "[api]") {
  const auto vtp = vtp_from_legacy_vtk(two_triangles);
  REQUIRE(vtp);
  CHECK(python_xml(*vtp, "p = r.find('PolyData/Piece'); a = p.findall('.//DataArray'); "
                         "print(p.get('NumberOfPoints'), p.get('NumberOfPolys'), '|'.join(x.text for x in a))") ==
        "4 2 0 0 0 1 0 0 0 1 0 1 1 0.5|0 1 2 1 3 2|3 6|1.01 0.99");
}

TEST_CASE("a mesh without cell data converts without a CellData block", "[api]") {
  const std::string geometry = two_triangles.substr(0, two_triangles.find("CELL_DATA"));
  const auto vtp = vtp_from_legacy_vtk(geometry);
  REQUIRE(vtp);
  CHECK(vtp->find("CellData") == std::string::npos);
}

TEST_CASE("text that is not what the engine writes converts to nothing", "[api]") {
  CHECK_FALSE(vtp_from_legacy_vtk(""));
  CHECK_FALSE(vtp_from_legacy_vtk(two_triangles.substr(0, two_triangles.size() / 2)));  // cut short mid-write
  std::string quad = two_triangles;
  quad.replace(quad.find("POLYGONS 2 8"), 12, "POLYGONS 2 9");
  CHECK_FALSE(vtp_from_legacy_vtk(quad));
  std::string markup = two_triangles;
  markup.replace(markup.find("1.01"), 4, "<x/>");
  CHECK_FALSE(vtp_from_legacy_vtk(markup));
  std::string trailing = two_triangles + "0.5\n";
  CHECK_FALSE(vtp_from_legacy_vtk(trailing));
}

TEST_CASE("the collection is well-formed XML naming each file at its time", "[api]") {
  const std::string pvd = pvd_collection({{0.0, "a_t0.vtp"}, {0.1, "a_t0.1.vtp"}, {2.5, "a_t2.5.vtp"}});
  CHECK(python_xml(pvd, "print(r.get('type'), ' '.join(d.get('timestep') + '=' + d.get('file') for d in r.iter('DataSet')))") ==
        "Collection 0=a_t0.vtp 0.1=a_t0.1.vtp 2.5=a_t2.5.vtp");
}
