// Boost.URL's compiled part, built once here for the daemon, the CLI and the tests: Debian ships
// the headers of 1.81 but no libboost_url.
#include <boost/url/src.hpp>
