// A reader's samples, taken as Fast DDS delivers them and handed to the thread that waits for
// them: that thread wakes once per sample. Waiting on the reader itself
// (wait_for_unread_message) woke it and then blocked it again on the reader's lock, which
// Fast DDS's receive thread still held (ICD.md, "Waiting and timing").
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "acs/bus/roster.hpp"

namespace acs::bus {

class Inbox : public eprosima::fastdds::dds::DataReaderListener {
 public:
  //! Holds at most `depth` samples: the oldest go first.
  Inbox(eprosima::fastdds::dds::TypeSupport type, std::size_t depth);

  struct Sample {
    std::shared_ptr<const void> data;  //!< of the reader's type
    PeerId from;                       //!< its writer's participant
  };
  //! The oldest sample not handed out yet, waiting up to timeout for one. Const because Fast
  //! DDS hands a reader's listener back const; what it changes is the queue it guards.
  std::optional<Sample> next(std::chrono::duration<double> timeout) const;

  //! In Fast DDS's receive thread: takes every valid sample and wakes the waiting thread.
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

 private:
  eprosima::fastdds::dds::TypeSupport type_;
  std::size_t depth_;
  mutable std::mutex mutex_;
  mutable std::condition_variable arrived_;
  mutable std::deque<Sample> samples_;
};

}  // namespace acs::bus
