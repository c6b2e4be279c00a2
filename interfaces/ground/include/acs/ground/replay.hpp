// A recording played into the console with no bus at all (interfaces/ICD.md, "Ground
// console: recordings"): the messages go through the Feed at their recorded pace, so the
// page draws them as it drew them live.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>

#include "acs/ground/feed.hpp"

namespace acs::ground {

class Replay {
 public:
  //! Reads the whole file once: "" or why it cannot be replayed (one line); *messages gets
  //! the number of messages on the acs/ topics.
  static std::string check(const std::filesystem::path& path, std::uint64_t* messages);

  //! Starts playing on its own thread, speed times the recorded pace.
  Replay(std::filesystem::path path, Feed& feed, double speed);
  //! Stops and joins the thread.
  ~Replay();
  Replay(const Replay&) = delete;
  Replay& operator=(const Replay&) = delete;

  //! Set when the last message has been played (or the file failed: see error()).
  const std::atomic<bool>& ended() const { return ended_; }
  std::uint64_t played() const { return played_; }

 private:
  void play();

  std::filesystem::path path_;
  Feed& feed_;
  double speed_;
  std::atomic<bool> ended_{false};
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> played_{0};
  std::thread thread_;
};

}  // namespace acs::ground
