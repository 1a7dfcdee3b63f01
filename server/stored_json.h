// stored_json.h: integers read out of the JSON documents a store keeps (the curriculum's and
// the counters), which come from a file and are not trusted. nlohmann's get<int>() of a number
// that is a float out of int's range is undefined behaviour (tests/fuzz/fuzz_store_reader.cpp
// found it: {"stage": 1e300}); these take an integer in T's range only, and throw
// std::runtime_error naming the key otherwise. Used by Curriculum::restore and Learner::restore.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vbrl {

template <class T>
T stored_integer(const nlohmann::json& value, const std::string& key) {
  const bool fits = value.is_number_unsigned()  ? std::in_range<T>(value.get<std::uint64_t>())
                    : value.is_number_integer() ? std::in_range<T>(value.get<std::int64_t>())
                                                : false;
  if (!fits) {
    const std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    throw std::runtime_error("stored '" + key + "' is " + text + ", not an integer in range");
  }
  return value.get<T>();
}

// doc[key], which must be there (nlohmann's out_of_range otherwise, as at() throws).
template <class T>
T stored_integer_at(const nlohmann::json& doc, const std::string& key) {
  return stored_integer<T>(doc.at(key), key);
}

// doc[key], an array of integers in T's range.
template <class T>
std::vector<T> stored_integers_at(const nlohmann::json& doc, const std::string& key) {
  const nlohmann::json& array = doc.at(key);
  if (!array.is_array()) throw std::runtime_error("stored '" + key + "' is not an array");
  std::vector<T> values;
  values.reserve(array.size());
  for (const nlohmann::json& v : array) values.push_back(stored_integer<T>(v, key));
  return values;
}

}  // namespace vbrl
