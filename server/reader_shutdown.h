// reader_shutdown.h: how a part of qserver deletes a reader whose listener reaches it through
// a pointer the part owns. The pointer is emptied under the learner's mutex first, so a
// listener that runs on finds no reader (and returns); the reader is then deleted with the
// mutex released, because dds_delete waits for a listener in progress, which may be waiting
// for that mutex. A mission request's listener fired by an agent leaving during a shutdown
// once found a reader half deleted (SIGSEGV, tests/test_crash.cpp).
#pragma once

#include <memory>
#include <mutex>

namespace vbrl {

template <typename R>
void close_reader(std::unique_ptr<R>& owned, std::mutex& learner_mutex) {
  std::unique_ptr<R> closing;
  {
    std::lock_guard lock(learner_mutex);
    closing = std::move(owned);
  }
  closing.reset();
}

}  // namespace vbrl
