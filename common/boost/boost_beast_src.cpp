// Boost.Beast's non-template code, compiled once here instead of in every file that includes
// Beast (BOOST_BEAST_SEPARATE_COMPILATION, set on everything that links ghostflow_boost).
#include <boost/beast/src.hpp>
