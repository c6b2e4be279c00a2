// acs-ground's work between its flags and its summary: the dictionary, the recorder, the
// bus or the replay, and the server, set up in that order and run until a signal.
#pragma once

#include <csignal>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "acs/bus/participant.hpp"
#include "acs/ground/feed.hpp"
#include "acs/ground/server.hpp"

namespace acs::ground {

struct GroundOptions {
  bus::BusOptions bus;
  ServerOptions server;
  FeedOptions feed;
  std::filesystem::path dictionary;
  std::optional<std::filesystem::path> record;
  std::optional<std::filesystem::path> replay;  //!< set: no bus at all
  double replay_speed = 1.0;
};

//! How the bridge ended; the main maps it to its exit code.
enum class GroundEnd {
  Stopped,   //!< by the stop flag, after serving
  BadInput,  //!< the dictionary, the page folder, the replay file or a recording already
             //!< there, before anything started
  Failed,    //!< a recording, the listener or the participant could not be made or finished
};

struct GroundOutcome {
  GroundEnd end = GroundEnd::Stopped;
  std::string summary;  //!< one line: what was served, or what went wrong
};

//! Runs the bridge until *stop is set; the ready line ("serving http://…") goes to out.
GroundOutcome runGround(const GroundOptions& options, const volatile std::sig_atomic_t* stop,
                        std::ostream& out);

}  // namespace acs::ground
