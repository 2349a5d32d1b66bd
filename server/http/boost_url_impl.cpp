// Boost.URL's sources, compiled once into the daemon (Boost 1.81's header-only mode for URL; the
// Debian package ships no compiled libboost_url).
#include <boost/url/src.hpp>
