#include "api/snapshot_formats.hpp"

#include <cctype>
#include <charconv>
#include <sstream>

namespace ghostflow::server {

namespace {

// Splits the legacy file into whitespace-separated words, and reads them in order.
class Words {
 public:
  explicit Words(std::string_view text) : text_(text) {}

  std::optional<std::string_view> next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  bool expect(std::string_view word) { return next() == word; }
  std::optional<long long> count() {
    const auto w = next();
    if (!w) return std::nullopt;
    long long n = 0;
    const auto [end, ec] = std::from_chars(w->data(), w->data() + w->size(), n);
    if (ec != std::errc() || end != w->data() + w->size() || n < 0) return std::nullopt;
    return n;
  }
  // Skips the rest of the current line and its end (before the title, which may hold anything).
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) ++pos_;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
  std::string_view text_;
  std::size_t pos_ = 0;
};

// A number as the legacy file writes it; copied to the XML as it is, so checked to be one.
bool is_number(std::string_view w) {
  double v = 0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  return ec == std::errc() && end == w.data() + w.size();
}

// Appends `n` numbers from `words`, separated by spaces; false if any is missing or not a number.
bool copy_numbers(Words& words, long long n, std::string& out) {
  for (long long i = 0; i < n; ++i) {
    const auto w = words.next();
    if (!w || !is_number(*w)) return false;
    if (i) out += ' ';
    out += *w;
  }
  return true;
}

// The shortest text that reads back as `t` (0.1, not 0.10000000000000001).
std::string shortest(double t) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, t);
  return std::string(buf, r.ptr);
}

}  // namespace

std::optional<std::string> vtp_from_legacy_vtk(std::string_view vtk) {
  Words words(vtk);
  // "# vtk DataFile Version 3.0", then the title line.
  if (!words.expect("#") || !words.expect("vtk") || !words.expect("DataFile") || !words.expect("Version") ||
      !words.next())
    return std::nullopt;
  words.skip_line();  // the rest of the version line
  words.skip_line();  // the title
  if (!words.expect("ASCII") || !words.expect("DATASET") || !words.expect("POLYDATA") || !words.expect("POINTS"))
    return std::nullopt;
  const auto points = words.count();
  if (!points || !words.expect("double")) return std::nullopt;
  std::string xyz;
  if (!copy_numbers(words, 3 * *points, xyz)) return std::nullopt;

  if (!words.expect("POLYGONS")) return std::nullopt;
  const auto polys = words.count();
  const auto size = words.count();
  if (!polys || !size || *size != 4 * *polys) return std::nullopt;  // triangles only
  std::string connectivity, offsets;
  for (long long i = 0; i < *polys; ++i) {
    if (!words.expect("3")) return std::nullopt;
    std::string tri;
    if (!copy_numbers(words, 3, tri)) return std::nullopt;
    connectivity += (i ? " " : "") + tri;
    offsets += (i ? " " : "") + std::to_string(3 * (i + 1));
  }

  // Cell scalars: "CELL_DATA n", "SCALARS name double 1", "LOOKUP_TABLE default", n numbers.
  std::string cell_data;
  if (const auto w = words.next()) {
    if (*w != "CELL_DATA" || words.count() != polys || !words.expect("SCALARS")) return std::nullopt;
    const auto name = words.next();
    if (!name || !words.expect("double") || !words.expect("1") || !words.expect("LOOKUP_TABLE") ||
        !words.expect("default"))
      return std::nullopt;
    for (const char c : *name)  // becomes an XML attribute: letters, digits and '_' only
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return std::nullopt;
    std::string values;
    if (!copy_numbers(words, *polys, values) || words.next()) return std::nullopt;
    const std::string n(*name);
    cell_data = "      <CellData Scalars=\"" + n + "\">\n        <DataArray type=\"Float64\" Name=\"" + n +
                "\" format=\"ascii\">" + values + "</DataArray>\n      </CellData>\n";
  }

  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <PolyData>\n"
      "    <Piece NumberOfPoints=\"" + std::to_string(*points) + "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(*polys) + "\">\n"
      "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">" + xyz +
      "</DataArray>\n      </Points>\n"
      "      <Polys>\n"
      "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" + connectivity + "</DataArray>\n"
      "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offsets + "</DataArray>\n"
      "      </Polys>\n" + cell_data +
      "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

std::string pvd_collection(const std::vector<std::pair<double, std::string>>& datasets) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  // The names are the listing's (letters, digits, '.', '-', '_': file_stem_of), safe in an attribute.
  for (const auto& [t, file] : datasets)
    out << "    <DataSet timestep=\"" << shortest(t) << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  return out.str();
}

}  // namespace ghostflow::server
