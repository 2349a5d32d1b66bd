// Boost.URL's compiled part, built here: Debian ships the headers of 1.81 but no libboost_url.
#include <boost/url/src.hpp>
