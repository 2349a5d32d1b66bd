#pragma once
// Just enough SVG to draw line charts and scatter plots: lines, polylines, rectangles, circles,
// text, groups. Text is escaped here, once, because job names come from users.
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ghostflow::cli {

std::string xml_escape(const std::string& s);

class SvgWriter {
 public:
  SvgWriter(double width, double height);

  // `attrs` is raw attribute text (` class="x" stroke="red"`), written by this program only.
  void line(double x1, double y1, double x2, double y2, const std::string& attrs);
  void polyline(const std::vector<std::pair<double, double>>& points, const std::string& attrs);
  void rect(double x, double y, double w, double h, const std::string& attrs);
  void circle(double cx, double cy, double r, const std::string& attrs);
  void text(double x, double y, const std::string& content, const std::string& attrs);
  void open_group(const std::string& attrs);
  void close_group();

  std::string finish();  // the document; the writer is spent afterwards

 private:
  std::ostringstream out_;
  int depth_ = 0;
};

}  // namespace ghostflow::cli
