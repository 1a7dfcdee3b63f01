// string_map.h: a hash map keyed by std::string that is also looked up by std::string_view
// (C++20's transparent hashing), so a lookup by a wire string (common/wire_string.h's
// wire_view) builds no std::string. Used for the server's per-agent, per-batch and
// per-partition maps, which are looked up on every report.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace vbrl {

struct StringHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};

template <typename T>
using StringMap = std::unordered_map<std::string, T, StringHash, std::equal_to<>>;

}  // namespace vbrl
