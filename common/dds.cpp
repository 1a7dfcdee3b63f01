// dds.cpp: entity ownership, the default loopback domain, DDS Security identities, the waitset.
#include "common/dds.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "dds_default_config.h"

#include <atomic>

#include <spdlog/spdlog.h>

namespace vbrl::dds {

dds_return_t check(dds_return_t rc, const char* what) {
  if (rc < 0) throw DdsError(std::string(what) + ": " + dds_strretcode(rc));
  return rc;
}

void Entity::reset() {
  if (handle_ > 0) dds_delete(handle_);
  handle_ = 0;
}

std::optional<SecurityIdentity> security_from_env() {
  const char* value = std::getenv("VBRL_SECURITY");
  if (value == nullptr || *value == '\0') return std::nullopt;
  const std::string v(value);
  const std::size_t colon = v.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == v.size()) {
    throw DdsError("VBRL_SECURITY='" + v + "': expected DIR:ROLE (a directory made by deploy/security.sh and a role in it)");
  }
  return SecurityIdentity{v.substr(0, colon), v.substr(colon + 1)};
}

namespace {

// The files an identity presents, each checked before Cyclone sees it: the plugins only say
// "not allowed by security" when one is missing.
std::string identity_file(const SecurityIdentity& id, const std::string& relative) {
  const std::string path = id.dir + "/" + relative;
  if (::access(path.c_str(), R_OK) != 0) {
    throw DdsError("DDS Security identity '" + id.dir + ":" + id.role + "': cannot read " + path + " (" +
                   std::strerror(errno) + "); deploy/security.sh DIR creates it");
  }
  return "file:" + path;
}

// The participant QoS of the OMG DDS Security builtin plugins as Debian's Cyclone DDS ships
// them (libdds_security_auth, _ac, _crypto, found in libddsc's own plugin directory): the
// identity CA and the permissions CA are the one CA of deploy/security.sh.
Qos security_qos(const SecurityIdentity& id) {
  Qos q;
  const auto prop = [&q](const char* name, const std::string& value) { dds_qset_prop(q.get(), name, value.c_str()); };
  prop("dds.sec.auth.library.path", "dds_security_auth");
  prop("dds.sec.auth.library.init", "init_authentication");
  prop("dds.sec.auth.library.finalize", "finalize_authentication");
  prop("dds.sec.crypto.library.path", "dds_security_crypto");
  prop("dds.sec.crypto.library.init", "init_crypto");
  prop("dds.sec.crypto.library.finalize", "finalize_crypto");
  prop("dds.sec.access.library.path", "dds_security_ac");
  prop("dds.sec.access.library.init", "init_access_control");
  prop("dds.sec.access.library.finalize", "finalize_access_control");
  prop("dds.sec.auth.identity_ca", identity_file(id, "ca.pem"));
  prop("dds.sec.auth.identity_certificate", identity_file(id, id.role + "/cert.pem"));
  prop("dds.sec.auth.private_key", identity_file(id, id.role + "/key.pem"));
  prop("dds.sec.access.permissions_ca", identity_file(id, "ca.pem"));
  prop("dds.sec.access.governance", identity_file(id, "governance.p7s"));
  prop("dds.sec.access.permissions", identity_file(id, id.role + "/permissions.p7s"));
  return q;
}

}  // namespace

Participant::Participant(dds_domainid_t domain) : Participant(domain, security_from_env()) {}

Participant::Participant(dds_domainid_t domain, const std::optional<SecurityIdentity>& identity) {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri == nullptr || *uri == '\0') {
    // dds_create_domain takes the XML itself; the participant below then joins that domain.
    const dds_entity_t d = dds_create_domain(domain, kDefaultConfigXml);
    // PRECONDITION_NOT_MET: this process already created the domain (several participants).
    if (d != DDS_RETCODE_PRECONDITION_NOT_MET) domain_ = Entity(check(d, "dds_create_domain (loopback config)"));
    default_config_ = true;
  }
  if (identity) {
    const Qos q = security_qos(*identity);
    const std::string what = "dds_create_participant (DDS Security identity " + identity->dir + ":" + identity->role + ")";
    participant_ = Entity(check(dds_create_participant(domain, q.get(), nullptr), what.c_str()));
  } else {
    participant_ = Entity(check(dds_create_participant(domain, nullptr, nullptr), "dds_create_participant"));
  }
}

Entity make_publisher(const Participant& p, const std::string& partition) {
  if (partition.empty()) return Entity();
  Qos q;
  q.partition(partition);
  return Entity(check(dds_create_publisher(p.get(), q.get(), nullptr), "dds_create_publisher"));
}

Entity make_subscriber(const Participant& p, const std::string& partition) {
  if (partition.empty()) return Entity();
  Qos q;
  q.partition(partition);
  return Entity(check(dds_create_subscriber(p.get(), q.get(), nullptr), "dds_create_subscriber"));
}

WaitSet::WaitSet(const Participant& p)
    : waitset_(check(dds_create_waitset(p.get()), "dds_create_waitset")),
      guard_(check(dds_create_guardcondition(p.get()), "dds_create_guardcondition")) {
  check(dds_waitset_attach(waitset_.get(), guard_.get(), 0), "dds_waitset_attach guard");
}

void WaitSet::attach_reader(dds_entity_t reader) {
  Entity cond(check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition"));
  check(dds_waitset_attach(waitset_.get(), cond.get(), reader), "dds_waitset_attach reader");
  conditions_.push_back(std::move(cond));
}

void WaitSet::wait(std::chrono::milliseconds timeout) {
  check(dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(timeout.count())), "dds_waitset_wait");
  bool triggered = false;
  check(dds_read_guardcondition(guard_.get(), &triggered), "dds_read_guardcondition");
  if (triggered) check(dds_set_guardcondition(guard_.get(), false), "dds_set_guardcondition");
}

void WaitSet::wake() { check(dds_set_guardcondition(guard_.get(), true), "dds_set_guardcondition"); }

namespace {
std::atomic<std::uint64_t> g_listener_failures{0};
}  // namespace

void listener_failed(const DdsError& e) noexcept {
  const std::uint64_t n = ++g_listener_failures;
  if ((n & (n - 1)) == 0) spdlog::warn("a DDS call in a listener failed: {} ({} so far; a reader being deleted fails so)", e.what(), n);
}

std::uint64_t listener_failures() { return g_listener_failures.load(); }

}  // namespace vbrl::dds
