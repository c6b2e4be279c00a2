#include "acs/bus/inbox.hpp"

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

namespace acs::bus {

namespace dds = eprosima::fastdds::dds;

Inbox::Inbox(dds::TypeSupport type, std::size_t depth) : type_(std::move(type)), depth_(depth) {}

std::optional<Inbox::Sample> Inbox::next(std::chrono::duration<double> timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  // Not even a zero wait when there is nothing: the kernel's timer slack makes one last
  // about 50 µs.
  const bool empty =
      samples_.empty() && (timeout <= std::chrono::duration<double>::zero() ||
                           !arrived_.wait_for(lock, timeout, [this] { return !samples_.empty(); }));
  if (empty) {
    return std::nullopt;
  }
  Sample sample = std::move(samples_.front());
  samples_.pop_front();
  return sample;
}

void Inbox::on_data_available(dds::DataReader* reader) {
  bool taken = false;
  for (;;) {
    dds::TypeSupport type = type_;  // kept by the deleter: a sample may outlive the inbox
    std::shared_ptr<void> data(type.create_data(),
                               [type](void* p) mutable { type.delete_data(p); });
    dds::SampleInfo info;
    if (reader->take_next_sample(data.get(), &info) != ReturnCode_t::RETCODE_OK) {
      break;
    }
    if (!info.valid_data) {
      continue;
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    samples_.push_back(Sample{std::move(data), info.sample_identity.writer_guid().guidPrefix});
    if (samples_.size() > depth_) {
      samples_.pop_front();
    }
    taken = true;
  }
  if (taken) {
    arrived_.notify_one();
  }
}

}  // namespace acs::bus
