// Boost.Asio's non-template code, compiled once here instead of in every file that includes Asio
// (BOOST_ASIO_SEPARATE_COMPILATION, set on everything that links ghostflow_boost).
#include <boost/asio/impl/src.hpp>
