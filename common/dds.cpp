// dds.cpp: entity ownership, the default loopback domain, the waitset.
#include "common/dds.h"

#include <cstdlib>

#include "dds_default_config.h"

namespace vbrl::dds {

dds_return_t check(dds_return_t rc, const char* what) {
  if (rc < 0) throw DdsError(std::string(what) + ": " + dds_strretcode(rc));
  return rc;
}

void Entity::reset() {
  if (handle_ > 0) dds_delete(handle_);
  handle_ = 0;
}

Participant::Participant(dds_domainid_t domain) {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri == nullptr || *uri == '\0') {
    // dds_create_domain takes the XML itself; the participant below then joins that domain.
    const dds_entity_t d = dds_create_domain(domain, kDefaultConfigXml);
    // PRECONDITION_NOT_MET: this process already created the domain (several participants).
    if (d != DDS_RETCODE_PRECONDITION_NOT_MET) domain_ = Entity(check(d, "dds_create_domain (loopback config)"));
    default_config_ = true;
  }
  participant_ = Entity(check(dds_create_participant(domain, nullptr, nullptr), "dds_create_participant"));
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

}  // namespace vbrl::dds
