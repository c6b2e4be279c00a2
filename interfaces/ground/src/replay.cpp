#include "acs/ground/replay.hpp"

#include <chrono>

#include "acs/ground/command.hpp"
#include "acs/ground/mcap.hpp"

namespace acs::ground {

namespace {

using nlohmann::json;

// A message of ours (on one of our topics, in JSON) as its topic and JSON object; nullopt
// for another one, or, with *error naming its record, for one whose data is no such object.
std::optional<std::pair<TopicId, json>> ours(const McapMessage& m, std::string* error) {
  const std::optional<TopicId> topic = topicByName(m.topic);
  if (!topic || !acs::bus::topic(*topic).recorded || m.encoding != "json") {
    return std::nullopt;
  }
  std::string why;
  std::optional<json> j = readJson(m.data, &why);
  if (j && !j->is_object()) {
    j.reset();
    why = "not a JSON object";
  }
  if (!j) {
    *error = "message " + std::to_string(m.sequence) + " on " + m.topic + " (the record at byte " +
             std::to_string(m.record_at) + "): " + why;
    return std::nullopt;
  }
  return std::make_pair(*topic, std::move(*j));
}

}  // namespace

std::string Replay::check(const std::filesystem::path& path, std::uint64_t* messages) {
  McapReader reader(path);
  std::uint64_t n = 0;
  while (const auto m = reader.next()) {
    std::string error;
    if (ours(*m, &error)) {
      ++n;
    } else if (!error.empty()) {
      return path.string() + ": " + error;
    }
  }
  *messages = n;
  if (!reader.ok()) {
    return reader.error();
  }
  if (n == 0) {
    return path.string() + ": no JSON messages on the acs/ topics to replay";
  }
  return {};
}

Replay::Replay(std::filesystem::path path, Feed& feed, double speed)
    : path_(std::move(path)), feed_(feed), speed_(speed), thread_([this] { play(); }) {}

Replay::~Replay() {
  stop_ = true;
  thread_.join();
}

void Replay::play() {
  using Clock = std::chrono::steady_clock;
  McapReader reader(path_);
  const Clock::time_point start = Clock::now();
  std::uint64_t first_ns = 0;
  bool first = true;
  while (!stop_) {
    const auto m = reader.next();
    if (!m) {
      break;
    }
    std::string unplayable;  // none: check() has read every message already
    auto message = ours(*m, &unplayable);
    if (!message) {
      continue;
    }
    if (first) {
      first_ns = m->log_time_ns;
      first = false;
    }
    // Recorded pace: wait until this message's offset from the first, scaled by the speed,
    // in short sleeps so that a stop is seen at once.
    const double offset_s =
        m->log_time_ns > first_ns ? static_cast<double>(m->log_time_ns - first_ns) * 1e-9 : 0.0;
    const Clock::time_point due = start + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(offset_s / speed_));
    while (!stop_ && Clock::now() < due) {
      std::this_thread::sleep_for(
          std::min<Clock::duration>(due - Clock::now(), std::chrono::milliseconds(20)));
    }
    feed_.accept(message->first, std::move(message->second), m->log_time_ns, m->publish_time_ns);
    ++played_;
  }
  ended_ = true;
}

}  // namespace acs::ground
