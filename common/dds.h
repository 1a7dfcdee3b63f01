// dds.h: small RAII wrappers over the Cyclone DDS C API (there is no C++ binding package on
// Debian 12). Every entity is deleted with its owner; every call is checked on the next line
// and a failure throws DdsError naming the call and dds_strretcode. Used by qserver,
// sim_agent, real_agent, qctl and the end-to-end tests.
#pragma once

#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "vbrl.h"

namespace vbrl::dds {

struct DdsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws DdsError("what: <retcode text>") when rc is negative; returns rc otherwise.
dds_return_t check(dds_return_t rc, const char* what);

// Owns one dds_entity_t (participant, topic, reader, writer, waitset, condition).
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { reset(); }
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  dds_entity_t get() const { return handle_; }

 private:
  void reset();
  dds_entity_t handle_ = 0;
};

// A DDS Security identity made by deploy/security.sh (docs/DESIGN.md "DDS Security"): the
// directory holding ca.pem and governance.p7s, and the role whose ROLE/cert.pem, key.pem and
// permissions.p7s the participant presents (server, agent, control or observer).
struct SecurityIdentity {
  std::string dir;
  std::string role;
};

// The identity named by VBRL_SECURITY=DIR:ROLE, or none when it is unset or empty. Throws
// DdsError naming the variable when it has no ':' or a file the identity needs is missing.
std::optional<SecurityIdentity> security_from_env();

// A domain participant. When CYCLONEDDS_URI is unset the domain is created with vbrl's
// loopback-only configuration (deploy/cyclonedds-loopback.xml), so nothing leaves the host.
// With a security identity the participant authenticates with it and everything it sends is
// protected as the governance says (the network configuration is unchanged); without one it
// is an ordinary unsecured participant, which a secured domain neither lets in nor answers.
class Participant {
 public:
  // Secured when VBRL_SECURITY names an identity: the one switch for every vbrl binary.
  explicit Participant(dds_domainid_t domain);
  Participant(dds_domainid_t domain, const std::optional<SecurityIdentity>& identity);
  dds_entity_t get() const { return participant_.get(); }
  bool uses_default_config() const { return default_config_; }

 private:
  Entity domain_;
  Entity participant_;
  bool default_config_ = false;
};

// Maps a generated C type to its topic descriptor.
template <typename T> struct TypeTraits;
#define VBRL_DDS_TYPE(T) \
  template <> struct TypeTraits<T> { static const dds_topic_descriptor_t* descriptor() { return &T##_desc; } }
VBRL_DDS_TYPE(vbrl_msg_StateReport);
VBRL_DDS_TYPE(vbrl_msg_ActionCommand);
VBRL_DDS_TYPE(vbrl_msg_StateBatch);
VBRL_DDS_TYPE(vbrl_msg_ActionBatch);
VBRL_DDS_TYPE(vbrl_msg_MissionRequest);
VBRL_DDS_TYPE(vbrl_msg_Mission);
VBRL_DDS_TYPE(vbrl_msg_ControlRequest);
VBRL_DDS_TYPE(vbrl_msg_ControlReply);
VBRL_DDS_TYPE(vbrl_msg_ServerStatus);
VBRL_DDS_TYPE(vbrl_msg_RefereeCall);
VBRL_DDS_TYPE(vbrl_msg_ViewRequest);
VBRL_DDS_TYPE(vbrl_msg_SimPose);
VBRL_DDS_TYPE(vbrl_msg_SimFrame);
#undef VBRL_DDS_TYPE

// Owns a dds_qos_t.
class Qos {
 public:
  Qos() : qos_(dds_create_qos()) {}
  ~Qos() {
    if (qos_) dds_delete_qos(qos_);
  }
  Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* get() const { return qos_; }
  Qos& reliable() { dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_SECS(1)); return *this; }
  Qos& best_effort() { dds_qset_reliability(qos_, DDS_RELIABILITY_BEST_EFFORT, 0); return *this; }
  // A reader keeps at most `instances` keys (samples of further keys are refused).
  Qos& max_instances(int instances) { dds_qset_resource_limits(qos_, DDS_LENGTH_UNLIMITED, instances, DDS_LENGTH_UNLIMITED); return *this; }
  Qos& keep_last(int depth) { dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth); return *this; }
  Qos& transient_local() { dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL); return *this; }
  Qos& partition(const std::string& name) { dds_qset_partition1(qos_, name.c_str()); return *this; }
  // A writer offers (a reader asks) that it is known alive within lease_ms: DDS asserts it by
  // itself, and a reader hears of a writer whose process died about one lease later.
  Qos& automatic_liveliness(int lease_ms) { dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(lease_ms)); return *this; }

 private:
  dds_qos_t* qos_;
};

template <typename T>
Entity make_topic(const Participant& p, const char* name, const Qos& qos) {
  const dds_entity_t t = dds_create_topic(p.get(), TypeTraits<T>::descriptor(), name, qos.get(), nullptr);
  check(t, (std::string("dds_create_topic ") + name).c_str());
  return Entity(t);
}

// A publisher (partition non-empty) or a subscriber in one DDS partition; 0 (the
// participant's implicit one, the default partition "") when partition is empty.
Entity make_publisher(const Participant& p, const std::string& partition);
Entity make_subscriber(const Participant& p, const std::string& partition);

template <typename T>
class Writer {
 public:
  // partition: the DDS partition to publish in; empty = the default partition.
  Writer(const Participant& p, const char* topic_name, const Qos& qos, const std::string& partition = {})
      : topic_(make_topic<T>(p, topic_name, qos)),
        publisher_(make_publisher(p, partition)),
        writer_(check(dds_create_writer(publisher_.get() ? publisher_.get() : p.get(), topic_.get(), qos.get(), nullptr),
                      "dds_create_writer")) {}
  // Writes and sends at once, whether or not the domain batches writes.
  void write(const T& sample) const {
    write_batched(sample);
    flush();
  }
  // Writes without sending when the domain batches writes (Internal/WriteBatch, on in the
  // loopback config deploy/cyclonedds-loopback.xml): the sample is only on the wire after
  // the next flush(), together with every other one written since, in as few packets as
  // fit. Without batching this is write(). A caller that writes a burst (one per sample
  // taken) uses this and flushes once at the end of the burst.
  void write_batched(const T& sample) const { check(dds_write(writer_.get(), &sample), "dds_write"); }
  void flush() const { dds_write_flush(writer_.get()); }
  // The writer is done with the sample's instance (its key): readers may free it. A reply to
  // one client, say, so a reader's instances do not pile up with every client that came.
  void unregister(const T& sample) const { check(dds_unregister_instance(writer_.get(), &sample), "dds_unregister_instance"); }
  // The instance is gone for good (an agent leaving): readers see it disposed.
  void dispose(const T& sample) const { check(dds_dispose(writer_.get(), &sample), "dds_dispose"); }
  // Readers currently matched (used to wait for discovery before the first write).
  std::uint32_t matched() const {
    dds_publication_matched_status_t st{};
    check(dds_get_publication_matched_status(writer_.get(), &st), "dds_get_publication_matched_status");
    return st.current_count;
  }
  dds_entity_t get() const { return writer_.get(); }

 private:
  Entity topic_;
  Entity publisher_;
  Entity writer_;
};

// A DDS call failed inside a listener (common/dds.cpp: logged and counted, never thrown on).
void listener_failed(const DdsError& e) noexcept;
std::uint64_t listener_failures();

// A reader whose samples are taken in batches with loans (no copies for fixed-size types).
// With a handler it also installs a data-available listener, which runs the handler on
// Cyclone's receive thread: the lowest-latency way to react (no waitset wake-up).
template <typename T>
class Reader {
 public:
  using Handler = std::function<void(const T&)>;

  // partition: the DDS partition to subscribe in; empty = the default partition.
  Reader(const Participant& p, const char* topic_name, const Qos& qos, Handler on_sample = {},
         const std::string& partition = {})
      : topic_(make_topic<T>(p, topic_name, qos)), subscriber_(make_subscriber(p, partition)), handler_(std::move(on_sample)) {
    create(p, qos, handler_ ? &Reader::on_data_available : nullptr);
  }
  // With OnAvailable, the listener calls fn once per data-available event and fn takes the
  // samples itself (take_each), so it can act once on the whole burst (flush, say).
  struct OnAvailable {
    explicit OnAvailable(std::function<void()> f) : fn(std::move(f)) {}  // explicit: `{}` stays a Handler
    std::function<void()> fn;
  };
  Reader(const Participant& p, const char* topic_name, const Qos& qos, OnAvailable on_available, const std::string& partition = {})
      : topic_(make_topic<T>(p, topic_name, qos)),
        subscriber_(make_subscriber(p, partition)),
        on_available_(std::move(on_available.fn)) {
    create(p, qos, &Reader::on_burst_available);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Takes every available valid sample and calls f on each; returns the number taken.
  template <typename F>
  int take_each(F&& f) {
    int valid = 0;
    take_each_with_info([&](const T* sample, const T&, const dds_sample_info_t&) {
      if (!sample) return;
      f(*sample);
      ++valid;
    });
    return valid;
  }
  // Takes every available sample, valid or not, and calls f(sample, key, info) on each: sample is
  // nullptr for an invalid one (an instance's state changed: its writer left, or disposed it),
  // whose key fields are then in key (as Cyclone fills them). Returns the number taken.
  template <typename F>
  int take_each_with_info(F&& f) {
    int total = 0;
    for (;;) {
      void* samples[kBatch] = {nullptr};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_take(reader_.get(), samples, infos, kBatch, kBatch);
      check(n, "dds_take");
      for (int i = 0; i < n; ++i) {
        const T& key = *static_cast<const T*>(samples[i]);
        f(infos[i].valid_data ? &key : nullptr, key, infos[i]);
        ++total;
      }
      if (n > 0) dds_return_loan(reader_.get(), samples, n);
      if (n < kBatch) return total;
    }
  }
  std::uint32_t matched() const {
    dds_subscription_matched_status_t st{};
    check(dds_get_subscription_matched_status(reader_.get(), &st), "dds_get_subscription_matched_status");
    return st.current_count;
  }
  dds_entity_t get() const { return reader_.get(); }

 private:
  static constexpr int kBatch = 16;  // Cyclone clears a whole loan of this many samples per take
  void create(const Participant& p, const Qos& qos, void (*callback)(dds_entity_t, void*)) {
    dds_listener_t* listener = nullptr;
    if (callback) {
      listener = dds_create_listener(this);
      dds_lset_data_available(listener, callback);
    }
    reader_ = Entity(check(dds_create_reader(subscriber_.get() ? subscriber_.get() : p.get(), topic_.get(), qos.get(), listener),
                           "dds_create_reader"));
    if (listener) dds_delete_listener(listener);
  }
  // Listeners run on Cyclone's threads, from C: no exception may leave them. A take on a reader
  // that is being deleted (a process stopping) fails with DdsError; there is nothing left to take.
  static void on_data_available(dds_entity_t, void* arg) {
    auto* self = static_cast<Reader*>(arg);
    try {
      self->take_each(self->handler_);
    } catch (const DdsError& e) {
      listener_failed(e);
    }
  }
  static void on_burst_available(dds_entity_t, void* arg) {
    try {
      static_cast<Reader*>(arg)->on_available_();
    } catch (const DdsError& e) {
      listener_failed(e);
    }
  }
  Entity topic_;
  Entity subscriber_;
  Handler handler_;
  std::function<void()> on_available_;
  Entity reader_;
};

// A waitset over readers (data available) and a guard condition that wakes it for shutdown.
class WaitSet {
 public:
  explicit WaitSet(const Participant& p);
  void attach_reader(dds_entity_t reader);
  // Blocks until data is available on an attached reader, wake() is called, or timeout.
  void wait(std::chrono::milliseconds timeout);
  void wake();

 private:
  Entity waitset_;
  Entity guard_;
  std::vector<Entity> conditions_;
};

// Polls matched() until it reaches want or the timeout passes; true when matched.
template <typename E>
bool wait_for_match(const E& endpoint, std::uint32_t want, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (endpoint.matched() < want) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    dds_sleepfor(DDS_MSECS(10));
  }
  return true;
}

}  // namespace vbrl::dds
