// role_name.h: the names of the roles one qserver learns (issue 29: a shooter, a keeper, and any
// the config names), as agents name theirs on the wire (StateReport.role, MissionRequest.role,
// ControlRequest.role: string<31>) and the server's store names its sections (store.h). A name
// is 1 to 31 characters of [a-z0-9_], starting with a letter, so it is safe in logs, file names
// and SQL identifiers alike. The empty wire string means the server's first role.
#pragma once

#include <string_view>

namespace vbrl {

inline constexpr std::string_view kShooterRole = "shooter";  // every server's first role
inline constexpr std::size_t kMaxRoleName = 31;              // IDL string<31>

inline bool valid_role_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxRoleName || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

}  // namespace vbrl
