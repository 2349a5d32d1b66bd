#include "svg_writer.hpp"

#include <cstdio>

namespace ghostflow::cli {

namespace {

// Two decimals: a hundredth of a pixel is below what any viewer shows, and files stay small.
std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0 at all.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') out += ' ';
        else out += c;
    }
  }
  return out;
}

SvgWriter::SvgWriter(double width, double height) {
  out_ << R"(<?xml version="1.0" encoding="UTF-8"?>)" << '\n'
       << R"(<svg xmlns="http://www.w3.org/2000/svg" width=")" << px(width) << R"(" height=")" << px(height)
       << R"(" viewBox="0 0 )" << px(width) << ' ' << px(height)
       << R"(" font-family="Helvetica, Arial, sans-serif" font-size="12">)" << '\n';
}

void SvgWriter::line(double x1, double y1, double x2, double y2, const std::string& attrs) {
  out_ << "<line x1=\"" << px(x1) << "\" y1=\"" << px(y1) << "\" x2=\"" << px(x2) << "\" y2=\"" << px(y2) << '"'
       << attrs << "/>\n";
}

void SvgWriter::polyline(const std::vector<std::pair<double, double>>& points, const std::string& attrs) {
  out_ << "<polyline points=\"";
  for (std::size_t i = 0; i < points.size(); ++i)
    out_ << (i ? " " : "") << px(points[i].first) << ',' << px(points[i].second);
  out_ << "\" fill=\"none\"" << attrs << "/>\n";
}

void SvgWriter::rect(double x, double y, double w, double h, const std::string& attrs) {
  out_ << "<rect x=\"" << px(x) << "\" y=\"" << px(y) << "\" width=\"" << px(w) << "\" height=\"" << px(h) << '"'
       << attrs << "/>\n";
}

void SvgWriter::circle(double cx, double cy, double r, const std::string& attrs) {
  out_ << "<circle cx=\"" << px(cx) << "\" cy=\"" << px(cy) << "\" r=\"" << px(r) << '"' << attrs << "/>\n";
}

void SvgWriter::text(double x, double y, const std::string& content, const std::string& attrs) {
  out_ << "<text x=\"" << px(x) << "\" y=\"" << px(y) << '"' << attrs << '>' << xml_escape(content) << "</text>\n";
}

void SvgWriter::open_group(const std::string& attrs) {
  out_ << "<g" << attrs << ">\n";
  ++depth_;
}

void SvgWriter::close_group() {
  if (depth_ == 0) return;
  out_ << "</g>\n";
  --depth_;
}

std::string SvgWriter::finish() {
  while (depth_ > 0) close_group();
  out_ << "</svg>\n";
  return out_.str();
}

}  // namespace ghostflow::cli
