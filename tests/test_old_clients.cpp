// test_old_clients.cpp: a client of the protocol as it was before a field was added, on plain
// Cyclone DDS, against today's qserver (domain 163). MissionRequest gained reply_partition
// (issue 30); tests/old_wire/old_mission_client sends the older MissionRequest, without it,
// and reads vbrl/mission in the default partition. The types are @final, so the older
// MissionRequest is another type: Cyclone DDS 0.10.2 does not match its writer with the
// server's reader (XTypes assignability, at discovery), and such a client is not heard at all,
// as docs/PROTOCOL.md ("Versions") says; the server goes on unharmed. (Mission did not change,
// so its reader matches.)
#include <gtest/gtest.h>

#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

TEST(OldClients, AMissionRequestOfTheOlderTypeIsNotMatchedAndTheServerGoesOn) {
  const int domain = 163;
  const fs::path dir = temp_dir("old-mission-client");
  Process server({bin("qserver"), "--domain", std::to_string(domain), "--store", (dir / "vbrl.sqlite").string(), "--progress", "1"},
                 dir / "qserver.out");
  const std::string config = std::string(VBRL_SOURCE_DIR) + "/deploy/cyclonedds-loopback.xml";
  const fs::path out = dir / "old_client.out";
  const int rc = run({bin("old_mission_client"), std::to_string(domain), config, "old-client-1", "4"}, out, 60s);
  EXPECT_EQ(rc, 1) << read_file(out) << "\nqserver:\n" << server.output();
  EXPECT_NE(read_file(out).find("request writer matched 0 readers, mission reader matched 1 writers"), std::string::npos)
      << read_file(out);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

}  // namespace
}  // namespace vbrl::test
