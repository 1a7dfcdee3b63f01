// fastdds_types.h: vbrl's StateReport and ActionCommand (idl/vbrl.idl) as Fast DDS 2.9 types,
// written by hand from the IDL so the interop client needs no fastddsgen: the same fields in
// the same order, XCDR1 (plain CDR with its 4-byte encapsulation header), registered under
// the IDL's scoped names, keyed on agent_id. Used by fastdds_agent only.
#pragma once

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastrtps/utils/md5.h>

#include <cstdint>
#include <string>

namespace vbrl::fastdds {

struct StateReport {
  static constexpr const char* kTypeName = "vbrl::msg::StateReport";
  std::string agent_id;            // string<63>, the key
  std::uint32_t episode = 0, seq = 0;
  std::int32_t state = 0;          // index in the server's state layout
  double reward = 0;
  bool terminated = false, truncated = false, capped = false;
  std::uint32_t primitives = 0;
  std::uint8_t mode = 0;           // MODE_LEARN 0, MODE_EVAL 1
  std::uint32_t state_layout = 0;  // StateLayout::code(); the paper's 319 states: 51
  std::string reply_partition;     // string<63>
  std::uint8_t body = 0;           // BODY_SIM 0, BODY_REAL 1
  std::string role;                // string<31>; "" = the server's first role (the shooter)
  void write(eprosima::fastcdr::Cdr& c) const {
    c << agent_id << episode << seq << state << reward << terminated << truncated << capped << primitives << mode
      << state_layout << reply_partition << body << role;
  }
  void read(eprosima::fastcdr::Cdr& c) {
    c >> agent_id >> episode >> seq >> state >> reward >> terminated >> truncated >> capped >> primitives >> mode >>
        state_layout >> reply_partition >> body >> role;
  }
};

struct ActionCommand {
  static constexpr const char* kTypeName = "vbrl::msg::ActionCommand";
  std::string agent_id;            // string<63>, the key
  std::uint32_t episode = 0, seq = 0;  // echo of the report answered
  std::uint8_t action = 0;         // 0..8, common/action_space.h
  void write(eprosima::fastcdr::Cdr& c) const { c << agent_id << episode << seq << action; }
  void read(eprosima::fastcdr::Cdr& c) { c >> agent_id >> episode >> seq >> action; }
};

// The Fast DDS type support of T (one of the structs above).
template <class T>
class CdrType : public eprosima::fastdds::dds::TopicDataType {
 public:
  // Both types fit in 256 bytes: two string<63> (4-byte length + 64) and a few scalars.
  static constexpr std::uint32_t kMaxSize = 256;

  CdrType() {
    setName(T::kTypeName);
    m_typeSize = kMaxSize + 4;  // + the encapsulation header
    m_isGetKeyDefined = true;
  }

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    payload->encapsulation = cdr.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
    try {
      cdr.serialize_encapsulation();
      static_cast<const T*>(data)->write(cdr);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    payload->length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
    return true;
  }

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    try {
      cdr.read_encapsulation();
      static_cast<T*>(data)->read(cdr);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void*) override {
    return [] { return kMaxSize + 4; };
  }
  void* createData() override { return new T(); }
  void deleteData(void* data) override { delete static_cast<T*>(data); }

  // The DDSI key hash: the key's big-endian CDR; a string<63> key can exceed 16 bytes, so
  // it is always the MD5 of that serialization, as every vendor computes it.
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool) override {
    char key[4 + 64] = {};
    eprosima::fastcdr::FastBuffer buffer(key, sizeof key);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::BIG_ENDIANNESS);
    try {
      cdr << static_cast<const T*>(data)->agent_id;
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    ::MD5 md5;  // Fast DDS 2.9 declares it in the global namespace
    md5.init();
    md5.update(key, static_cast<unsigned>(cdr.getSerializedDataLength()));
    md5.finalize();
    for (int i = 0; i < 16; ++i) handle->value[i] = md5.digest[i];
    return true;
  }
};

}  // namespace vbrl::fastdds
