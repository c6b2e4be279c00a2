#include "acs/bus/ground_replay.hpp"

#include <chrono>

#include "acs/bus/ground_mcap.hpp"

namespace acs::bus {

namespace {

using nlohmann::json;

// A message worth playing: on one of our topics, a JSON object.
std::optional<std::pair<TopicId, json>> playable(const McapMessage& m) {
  const std::optional<TopicId> topic = topicByName(m.topic);
  if (!topic || m.encoding != "json") {
    return std::nullopt;
  }
  json j = json::parse(m.data, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    return std::nullopt;
  }
  return std::make_pair(*topic, std::move(j));
}

}  // namespace

std::string Replay::check(const std::filesystem::path& path, std::uint64_t* messages) {
  McapReader reader(path);
  std::uint64_t ours = 0;
  while (const auto m = reader.next()) {
    ours += playable(*m) ? 1 : 0;
  }
  *messages = ours;
  if (!reader.ok()) {
    return reader.error();
  }
  if (ours == 0) {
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
    auto message = playable(*m);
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

}  // namespace acs::bus
