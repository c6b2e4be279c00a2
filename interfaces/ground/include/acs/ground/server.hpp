// The console's HTTP and WebSocket server (interfaces/ICD.md, "Ground console: HTTP"): the
// page's files, the dictionary, the stream of batches to every page, and POST /command with
// its one answer. It composes the transport (transport.cpp), the access rules (access.hpp),
// the page's files (page_files.hpp) and the command tracking (command_tracker.hpp); Beast's
// sessions stay inside the library, behind this header.
#pragma once

#include <atomic>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "acs/ground/command.hpp"
#include "acs/ground/feed.hpp"

namespace acs::ground {

//! Where commands go: the bus, or nowhere (a replay).
class CommandLink {
 public:
  CommandLink() = default;
  virtual ~CommandLink() = default;
  CommandLink(const CommandLink&) = delete;
  CommandLink& operator=(const CommandLink&) = delete;
  //! Writes the command; false, and nothing written, when no FSW reads commands.
  virtual bool send(const CommandIn& command) = 0;
};

struct ServerOptions {
  std::string listen = "127.0.0.1";
  std::uint16_t port = 8080;  //!< 0: any free port (the one taken is printed)
  std::filesystem::path page_dir;
  std::string token;                 //!< empty: commands need none
  std::vector<std::string> origins;  //!< further origins of the page, e.g. http://ground:8080
  double command_timeout_s = 2.0;    //!< then the answer is OUTCOME_UNKNOWN
  double batch_period_s = 0.05;
  std::size_t client_backlog = 100;  //!< live batches a page may lag before it is dropped
  std::size_t max_pages = 32;
  std::size_t max_pages_per_client = 8;  //!< pages of one remote address
  std::size_t max_connections = 256;     //!< HTTP connections (pages apart)
  std::size_t max_connections_per_client = 32;
  std::size_t max_pending_commands = 16;
  std::string source;  //!< what the page shows as its source ("bus domain 201", a file)
  const std::atomic<bool>* replay_ended = nullptr;  //!< set: a replay, and when it is over
};

struct ServerReport {
  std::uint64_t pages = 0;         //!< WebSocket sessions opened
  std::uint64_t dropped = 0;       //!< pages dropped for lagging
  std::uint64_t refused = 0;       //!< requests refused (403, 401)
  std::uint64_t bad_requests = 0;  //!< requests not served as asked (400, 405, 413, 415, 431)
  std::uint64_t unavailable = 0;   //!< turned away for want of room, or of a bus (503)
  std::uint64_t evicted = 0;       //!< connections waiting for a request, closed for a newer
  std::uint64_t commands_sent = 0;
  std::uint64_t commands_answered = 0;  //!< within the timeout
  std::uint64_t commands_late = 0;      //!< answered after their OUTCOME_UNKNOWN
  std::uint64_t commands_unknown = 0;   //!< OUTCOME_UNKNOWN, and no answer since
  std::uint64_t commands_unsent = 0;    //!< no FSW read acs/command
};

class Server {
 public:
  Server(const ServerOptions& options, const Dictionary& dictionary, Feed& feed);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  //! Binds the address; "" or why not (one line).
  std::string listen();
  //! The port listened on (the one chosen when options.port was 0).
  std::uint16_t port() const;
  //! Commands go there; null (a replay): every command is refused.
  void setCommandLink(CommandLink* link);
  //! From any thread: a command response from the bus.
  void deliver(const CommandResponse& response);
  //! Serves until *stop is set.
  void run(const volatile std::sig_atomic_t* stop);
  ServerReport report() const;

  class Impl;  //!< defined in server.cpp

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace acs::ground
