// The commands the bridge sent and awaits the response of (interfaces/ICD.md, "Ground console:
// commands"): each is answered once, with its response or, after the timeout, as
// OUTCOME_UNKNOWN (the FSW may have applied it); a response that comes after that is counted
// late. Its timers run on the server's io_context, so all of it runs on the server's thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <nlohmann/json.hpp>

#include "acs/ground/access.hpp"
#include "acs/ground/command.hpp"

namespace acs::ground {

class CommandTracker {
 public:
  //! The one answer to a command: 200 with its response, or 504 OUTCOME_UNKNOWN; the body has
  //! seq, opcode, command, round_trip_ms, status and reason.
  using Answer = std::function<void(boost::beast::http::status, const nlohmann::json&)>;

  struct Counts {
    std::uint64_t answered = 0;  //!< within the timeout
    std::uint64_t late = 0;      //!< answered after their OUTCOME_UNKNOWN
    std::uint64_t unknown = 0;   //!< OUTCOME_UNKNOWN, and no answer since
  };

  //! The first sequence number is the wall clock's milliseconds (modulo 2^32).
  CommandTracker(boost::asio::io_context& io, const Dictionary& dictionary, double timeout_s,
                 std::size_t max_pending);

  //! The sequence number of the next command sent.
  std::uint32_t nextSeq() { return next_seq_++; }
  //! 503 while max_pending commands await their answers.
  std::optional<Refusal> refusal() const;
  //! The command was sent: answer gets its one answer.
  void await(const CommandIn& command, Answer answer);
  //! A command response from the bus (on the io_context's thread).
  void onResponse(const CommandResponse& response);

  std::size_t pending() const { return pending_.size(); }
  const Counts& counts() const { return counts_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Pending {
    Answer answer;
    CommandIn command;
    std::unique_ptr<boost::asio::steady_timer> timer;
    Clock::time_point sent;
  };
  void timedOut(std::uint32_t seq);
  void answer(std::uint32_t seq, boost::beast::http::status status, const nlohmann::json& extra);

  boost::asio::io_context& io_;
  const Dictionary& dictionary_;
  double timeout_s_;
  std::size_t max_pending_;
  std::map<std::uint32_t, Pending> pending_;
  std::set<std::uint32_t> unanswered_;  //!< answered OUTCOME_UNKNOWN, no answer since
  std::uint32_t next_seq_;
  Counts counts_;
};

}  // namespace acs::ground
