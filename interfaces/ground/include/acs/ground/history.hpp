// The history query (interfaces/ICD.md, "Ground console: history"): GET /history asks the
// bridge for what its bounded history holds of one streamed topic within a time window, the
// newest messages first kept when more match than the answer may carry.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "acs/ground/json.hpp"

namespace acs::ground {

//! One message's text, or a batch's, shared by every page it is sent to.
using Batch = std::shared_ptr<const std::string>;

//! The most messages one answer carries (a topic's 120 s at 50 Hz is 6000).
constexpr std::size_t kMaxHistoryMessages = 10000;

struct HistoryQuery {
  TopicId topic = TopicId::Telemetry;
  //! Receipt times [ms since the Unix epoch], both included.
  double start_ms = -std::numeric_limits<double>::infinity();
  double end_ms = std::numeric_limits<double>::infinity();
  std::size_t limit = kMaxHistoryMessages;
};

//! Parses the query string of GET /history ("topic=acs/telemetry&start=…&end=…&limit=…",
//! percent-encoded): nullopt and *error (one line saying what is allowed) for an unknown or
//! repeated key, a topic that is not streamed, a start or end that is not a finite number, a
//! start after the end, or a limit outside 1 … kMaxHistoryMessages.
std::optional<HistoryQuery> parseHistoryQuery(std::string_view query, std::string* error);

//! What the history holds of a query's topic: the messages in the window (oldest first, in
//! the stream's JSON form), whether older ones were left out for the limit, and the receipt
//! times of the oldest and newest message held of that topic, whatever the window.
struct HistoryAnswer {
  std::vector<Batch> messages;
  bool truncated = false;
  std::optional<double> oldest_ms;
  std::optional<double> newest_ms;
};

//! {"topic","start","end","limit","truncated","oldest","newest","messages":[…]}; an open
//! bound is null.
std::string historyText(const HistoryQuery& query, const HistoryAnswer& answer);

}  // namespace acs::ground
