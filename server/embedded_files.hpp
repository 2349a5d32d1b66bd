#pragma once
// Files compiled into the daemon (server/embed_files.cmake writes their tables at configure
// time), so that it reads nothing from the source tree at run time: the web page's files and the
// example jobs.
#include <span>
#include <string_view>

namespace ghostflow::server::embedded {

struct EmbeddedFile {
  std::string_view path;   // relative to its folder: "index.html", "vendor/uplot/uPlot.min.css"
  std::string_view bytes;
};

std::span<const EmbeddedFile> web_files();     // server/web/
std::span<const EmbeddedFile> example_jobs();  // schema/examples/*.json and paper/*.json

}  // namespace ghostflow::server::embedded
