// The console bridge's side of the bus: a reader on every topic but acs/command feeding the
// Feed (on Fast DDS's threads, as samples arrive), and the writer of acs/command, whose
// commands go to the Feed as they are sent.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "acs/bus/participant.hpp"
#include "acs/ground/feed.hpp"
#include "acs/ground/server.hpp"

namespace acs::ground {

class GroundBus : public CommandLink {
 public:
  //! on_response is called on a Fast DDS thread for every command response.
  GroundBus(const bus::BusOptions& options, Feed& feed,
            std::function<void(const CommandResponse&)> on_response);
  ~GroundBus() override;
  GroundBus(const GroundBus&) = delete;
  GroundBus& operator=(const GroundBus&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  //! Writes the command when an FSW reads acs/command; false, and nothing written, otherwise.
  bool send(const CommandIn& command) override;

 private:
  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(GroundBus& bus) : bus_(bus) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

   private:
    GroundBus& bus_;
  };
  void drain(eprosima::fastdds::dds::DataReader* reader);
  template <class Wire>
  void drainAs(eprosima::fastdds::dds::DataReader* reader, TopicId topic);

  Feed& feed_;
  std::function<void(const CommandResponse&)> on_response_;
  Listener listener_;
  // Declared after the listener: the participant (and its readers) goes first.
  std::unique_ptr<bus::Participant> participant_;
  eprosima::fastdds::dds::DataReader* readers_[kTopicCount] = {};
  eprosima::fastdds::dds::DataWriter* command_ = nullptr;
  std::string error_;
};

}  // namespace acs::ground
