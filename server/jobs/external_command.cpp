#include "jobs/external_command.hpp"

#define BOOST_PROCESS_USE_STD_FS
#include <boost/process/args.hpp>
#include <boost/process/child.hpp>
#include <boost/process/io.hpp>
#include <boost/process/pipe.hpp>
#include <boost/process/search_path.hpp>

#include <iterator>

namespace ghostflow::server {

CommandOutput run_external(const std::string& program, const std::vector<std::string>& args) {
  namespace bp = boost::process;
  CommandOutput out;
  try {
    bp::ipstream text;
    bp::child c(bp::search_path(program), bp::args = args, (bp::std_out & bp::std_err) > text);
    out.text.assign(std::istreambuf_iterator<char>(text), std::istreambuf_iterator<char>());
    c.wait();
    out.status = c.exit_code();
  } catch (const std::exception& e) {
    out.text = program + ": " + e.what();
  }
  while (!out.text.empty() && (out.text.back() == '\n' || out.text.back() == ' ')) out.text.pop_back();
  return out;
}

}  // namespace ghostflow::server
