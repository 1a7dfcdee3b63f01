// wire_string.h: the IDL's bounded strings (string<63>, string<255>: char arrays on the wire)
// to and from std::string, the one place both directions are written. Every side of the wire
// uses them: the server (wire_codec, server_node, qctl), the agents (robot_agent/), the
// dashboard and the benchmarks. A string from the wire is never trusted to be NUL-terminated.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>

namespace vbrl {

// The characters of `s` up to its first NUL or its whole capacity N, whichever comes first.
template <std::size_t N>
std::string_view wire_view(const char (&s)[N]) {
  return std::string_view(s, strnlen(s, N));
}

template <std::size_t N>
std::string from_wire(const char (&s)[N]) {
  return std::string(wire_view(s));
}

// `src` cut to N - 1 characters and NUL-terminated in `dst`.
template <std::size_t N>
void to_wire(char (&dst)[N], std::string_view src) {
  const std::size_t n = std::min(src.size(), N - 1);
  src.copy(dst, n);
  dst[n] = '\0';
}

}  // namespace vbrl
