// q_table.cpp: the table hash (q_table.h).
#include "server/q_table.h"

namespace vbrl {

std::uint64_t QTable::hash() const {
  std::uint64_t h = 1469598103934665603ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(values_.data());
  for (std::size_t i = 0; i < sizeof(double) * values_.size(); ++i) {
    h = (h ^ bytes[i]) * 1099511628211ull;
  }
  return h;
}

}  // namespace vbrl
