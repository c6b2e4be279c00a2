// The one path of every message the console sees, from the bus or from a replay
// (interfaces/ICD.md, "Ground console: stream"): recorded as it came, annotated for the
// page, batched for the pages every tick, and kept in a bounded history that a page opened
// late draws first.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "acs/ground/history.hpp"
#include "acs/ground/json.hpp"
#include "acs/ground/mcap.hpp"

namespace acs::ground {

struct FeedOptions {
  double history_s = 120.0;                   //!< [s] of state and telemetry kept
  std::size_t history_bytes = 64U << 20;      //!< and at most this much of it
  std::size_t kept_events = 512;              //!< events kept whatever their age
  std::size_t kept_responses = 256;           //!< command responses kept whatever their age
  std::size_t history_batch_messages = 2000;  //!< messages per history batch
};

class Feed {
 public:
  //! recorder may be null (no --record); it gets every message of every topic.
  Feed(const Dictionary& dictionary, const FeedOptions& options, McapWriter* recorder);

  //! From any thread: one message in its IDL JSON form, with the time it arrived and the
  //! time its writer stamped [ns since the Unix epoch; 0 when unknown].
  void accept(TopicId topic, nlohmann::json message, std::uint64_t receive_ns,
              std::uint64_t source_ns);
  //! A command this bridge sends, so that its response is described whatever comes first.
  void noteCommand(const CommandIn& command);

  //! The messages since the last call as one batch text (null when none); they join the
  //! history.
  Batch takeBatch();
  //! The history, oldest first, as batch texts.
  std::vector<Batch> history() const;
  //! What the history holds of the query's topic in its window (GET /history).
  HistoryAnswer query(const HistoryQuery& query) const;

  std::array<std::uint64_t, kTopicCount> counts() const;
  //! The recorder's file is flushed (a crash then loses at most what came since).
  void flushRecorder();

 private:
  struct Entry {
    TopicId topic;
    double t_ms;
    Batch text;
  };
  //! The entries the topic's messages are kept in.
  const std::deque<Entry>& keptOf(TopicId topic) const;
  void prune();

  FeedOptions options_;
  McapWriter* recorder_;
  std::array<std::uint16_t, kTopicCount> channels_{};
  mutable std::mutex mutex_;
  Annotator annotator_;
  std::vector<Entry> pending_;  //!< since the last batch
  std::deque<Entry> timed_;     //!< state and telemetry, by age
  std::size_t timed_bytes_ = 0;
  std::deque<Entry> events_;
  std::deque<Entry> responses_;
  std::deque<Entry> target_;  //!< the newest target only
  std::array<std::uint64_t, kTopicCount> counts_{};
};

//! Wraps message texts into one batch text {"type":"batch","history":…,"messages":[…]}.
std::string batchText(const std::vector<Batch>& messages, bool history);

}  // namespace acs::ground
