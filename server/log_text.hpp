#pragma once
// Text from a client (a request target, a job name, an error message that quotes the body) goes
// into a log line only through log_quoted(): one event per line stays one line, and a value
// cannot forge `key=value` pairs or a second event, whatever bytes the client sent.
#include <string>
#include <string_view>

namespace ghostflow::server {

// `"..."` with `"` and `\` escaped by a backslash and every byte outside printable ASCII
// (control characters, DEL, the bytes of non-ASCII UTF-8) written as \xNN.
std::string log_quoted(std::string_view text);

// The daemon's log line: `<UTC time> <level> event key=value ...`. Its job processes write to the
// same stderr, so they use it too.
inline constexpr const char* daemon_log_pattern = "%Y-%m-%dT%H:%M:%S.%fZ %l %v";

}  // namespace ghostflow::server
