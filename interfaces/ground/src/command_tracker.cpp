#include "acs/ground/command_tracker.hpp"

#include <sstream>
#include <string>

namespace acs::ground {

using nlohmann::json;
namespace http = boost::beast::http;

namespace {

constexpr std::size_t kMaxUnanswered = 4096;  // commands of unknown outcome whose answer is awaited

}  // namespace

CommandTracker::CommandTracker(boost::asio::io_context& io, const Dictionary& dictionary,
                               double timeout_s, std::size_t max_pending)
    : io_(io),
      dictionary_(dictionary),
      timeout_s_(timeout_s),
      max_pending_(max_pending),
      // Sequence numbers from the wall clock in ms (modulo 2^32, 49.7 days): a restarted
      // bridge, or a second one, never reuses a recent one unless it sent more than one
      // command per millisecond since it started.
      next_seq_(static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                               std::chrono::system_clock::now().time_since_epoch())
                                               .count())) {}

std::optional<Refusal> CommandTracker::refusal() const {
  if (pending_.size() < max_pending_) {
    return std::nullopt;
  }
  return Refusal{http::status::service_unavailable,
                 std::to_string(pending_.size()) + " commands await their answers; retry later"};
}

// The answer comes with the response (onResponse) or, after the timeout, as OUTCOME_UNKNOWN:
// the FSW may have applied the command and its answer be on its way.
void CommandTracker::await(const CommandIn& c, Answer answer) {
  auto timer = std::make_unique<boost::asio::steady_timer>(io_);
  timer->expires_after(
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s_)));
  timer->async_wait([this, seq = c.seq](boost::system::error_code ec) {
    if (!ec) {
      timedOut(seq);
    }
  });
  pending_.emplace(c.seq, Pending{std::move(answer), c, std::move(timer), Clock::now()});
}

void CommandTracker::timedOut(std::uint32_t seq) {
  if (pending_.count(seq) == 0) {
    return;
  }
  ++counts_.unknown;
  if (unanswered_.size() >= kMaxUnanswered) {
    unanswered_.erase(unanswered_.begin());  // still unknown, no longer awaited
  }
  unanswered_.insert(seq);
  std::ostringstream why;
  why << "no answer within " << timeout_s_
      << " s: the FSW may have applied it or not; not re-sent; an answer that comes later "
         "is streamed to the pages and counted late";
  answer(seq, http::status::gateway_timeout,
         {{"status", "OUTCOME_UNKNOWN"}, {"reason", why.str()}});
}

void CommandTracker::answer(std::uint32_t seq, http::status status, const json& extra) {
  auto it = pending_.find(seq);
  Pending& p = it->second;
  json body = {
      {"seq", seq},
      {"opcode", p.command.opcode},
      {"command", commandJson(p.command, dictionary_)},
      {"round_trip_ms", std::chrono::duration<double, std::milli>(Clock::now() - p.sent).count()}};
  body.update(extra);
  const Answer reply = std::move(p.answer);
  pending_.erase(it);
  reply(status, body);
}

void CommandTracker::onResponse(const CommandResponse& r) {
  const auto it = pending_.find(r.seq);
  if (it == pending_.end()) {
    // Not ours, or late: the stream shows it to the pages either way.
    if (unanswered_.erase(r.seq) > 0) {
      --counts_.unknown;
      ++counts_.late;
    }
    return;
  }
  ++counts_.answered;
  it->second.timer->cancel();
  answer(r.seq, http::status::ok, responseJson(r, &it->second.command, dictionary_));
}

}  // namespace acs::ground
