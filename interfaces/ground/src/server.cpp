#include "acs/ground/server.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <optional>
#include <string>

#include "acs/ground/access.hpp"
#include "acs/ground/command_tracker.hpp"
#include "acs/ground/history.hpp"
#include "acs/ground/page_files.hpp"
#include "transport.hpp"

namespace acs::ground {

using nlohmann::json;

namespace {

constexpr auto kFlushPeriod = std::chrono::seconds(1);

// A header's value (empty if absent), as the standard's string_view.
std::string_view fieldOf(const Request& req, http::field f) {
  const beast::string_view v = req[f];
  return {v.data(), v.size()};
}

// The media type of a Content-Type, before its parameters, is application/json (any case).
bool isJson(std::string_view content_type) {
  std::string type(content_type.substr(0, content_type.find(';')));
  type.erase(type.find_last_not_of(" \t") + 1);
  std::transform(type.begin(), type.end(), type.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return type == "application/json";
}

// A header the bridge judges by, given twice: which one a check reads is a guess.
std::optional<Refusal> twiceGiven(const Request& req) {
  for (const http::field f : {http::field::host, http::field::origin, http::field::authorization,
                              http::field::content_type}) {
    if (req.count(f) > 1) {
      return Refusal{http::status::bad_request, "the header " + std::string(http::to_string(f)) +
                                                    " is given twice: give it once"};
    }
  }
  return std::nullopt;
}

TransportLimits limitsOf(const ServerOptions& o) {
  return {o.client_backlog, o.max_pages, o.max_pages_per_client, o.max_connections,
          o.max_connections_per_client};
}

}  // namespace

class Server::Impl {
 public:
  Impl(const ServerOptions& options, const Dictionary& dictionary, Feed& feed);

  std::string listen();
  void run(const volatile std::sig_atomic_t* stop);
  std::uint16_t port() const { return options_.port; }
  void setLink(CommandLink* link) { link_ = link; }
  //! From any thread: handled on the server's.
  void deliver(const CommandResponse& r) {
    net::post(io_, [this, r] { tracker_.onResponse(r); });
  }
  ServerReport report() const;

 private:
  void route(const std::shared_ptr<HttpSession>& session, Request&& req);
  void join(PageSession& page);
  //! Counts a request turned away by its kind: not allowed (401, 403), no room or no bus
  //! (503), or not a request the bridge serves (any other).
  void countRefusal(http::status status);
  //! Answers a refusal with its status and reason; keep_alive as the request asks.
  void refuse(HttpSession& session, const Request& req, const Refusal& r, bool keep_alive);
  void tick();
  void shutdown();
  void command(const std::shared_ptr<HttpSession>& session, const Request& req);
  void history(HttpSession& session, const Request& req);
  std::optional<Refusal> commandRefusal(const Request& req) const;
  Response staticFile(const Request& req) const;
  std::string status() const;
  std::string hello() const;

  net::io_context io_{1};  // first member: it outlives every session and timer below
  ServerOptions options_;
  const Dictionary& dictionary_;
  Feed& feed_;
  CommandLink* link_ = nullptr;
  Transport transport_;
  CommandTracker tracker_;
  std::optional<Access> access_;  //!< once the port is known
  net::steady_timer ticker_{io_};
  const volatile std::sig_atomic_t* stop_ = nullptr;
  // What the server itself refused or sent; the transport and the tracker count the rest.
  std::uint64_t refused_ = 0;
  std::uint64_t bad_requests_ = 0;
  std::uint64_t unavailable_ = 0;
  std::uint64_t commands_sent_ = 0;
  std::uint64_t commands_unsent_ = 0;
  SteadyClock::time_point last_flush_ = SteadyClock::now();
  bool replay_end_sent_ = false;
};

Server::Impl::Impl(const ServerOptions& options, const Dictionary& dictionary, Feed& feed)
    : options_(options),
      dictionary_(dictionary),
      feed_(feed),
      transport_(
          io_, limitsOf(options),
          [this](const std::shared_ptr<HttpSession>& s, Request&& req) {
            route(s, std::move(req));
          },
          [this](PageSession& page) { join(page); }),
      tracker_(io_, dictionary, options.command_timeout_s, options.max_pending_commands) {}

std::string Server::Impl::listen() {
  if (std::string e = transport_.listen(options_.listen, options_.port); !e.empty()) {
    return e;
  }
  options_.port = transport_.port();
  access_.emplace(options_.listen, options_.port, options_.origins, options_.token);
  return {};
}

void Server::Impl::run(const volatile std::sig_atomic_t* stop) {
  stop_ = stop;
  transport_.start();
  tick();
  io_.run();
}

void Server::Impl::tick() {
  if (*stop_ != 0) {
    shutdown();
    return;
  }
  if (Batch b = feed_.takeBatch()) {
    transport_.broadcast(b);
  }
  if (options_.replay_ended != nullptr && *options_.replay_ended && !replay_end_sent_) {
    replay_end_sent_ = true;
    transport_.broadcast(std::make_shared<const std::string>(R"({"type":"replay_end"})"));
  }
  if (SteadyClock::now() - last_flush_ >= kFlushPeriod) {
    feed_.flushRecorder();
    last_flush_ = SteadyClock::now();
  }
  ticker_.expires_after(std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(options_.batch_period_s)));
  ticker_.async_wait([this](beast::error_code ec) {
    if (!ec) {
      tick();
    }
  });
}

void Server::Impl::shutdown() {
  transport_.stop();
  io_.stop();
}

void Server::Impl::countRefusal(http::status status) {
  if (status == http::status::unauthorized || status == http::status::forbidden) {
    ++refused_;
  } else if (status == http::status::service_unavailable) {
    ++unavailable_;
  } else {
    ++bad_requests_;
  }
}

void Server::Impl::refuse(HttpSession& session, const Request& req, const Refusal& r,
                          bool keep_alive) {
  countRefusal(r.status);
  session.reply(respond(req.version(), keep_alive, r.status, errorBody(r.reason)));
}

void Server::Impl::route(const std::shared_ptr<HttpSession>& session, Request&& req) {
  try {
    const bool upgrade = websocket::is_upgrade(req);
    const bool post = req.method() == http::verb::post;
    if (auto twice = twiceGiven(req)) {
      refuse(*session, req, *twice, false);
      return;
    }
    if (auto refused = access_->requestRefusal(
            fieldOf(req, http::field::host), fieldOf(req, http::field::origin), upgrade || post)) {
      refuse(*session, req, *refused, false);
      return;
    }
    const std::string target(req.target().substr(0, req.target().find('?')));
    if (upgrade && target == "/ws") {
      const std::string_view offered = fieldOf(req, http::field::sec_websocket_protocol);
      if (auto refused = access_->streamRefusal(offered)) {
        refuse(*session, req, *refused, false);
        return;
      }
      if (const auto full = transport_.pageRefusal(session->client())) {
        refuse(*session, req, {http::status::service_unavailable, *full}, req.keep_alive());
        return;
      }
      session->upgrade(std::move(req), access_->streamProtocol(offered));
    } else if (post && target == "/command") {
      command(session, req);
    } else if (req.method() != http::verb::get) {
      refuse(*session, req,
             {http::status::method_not_allowed, "only GET, and POST /command, are served"},
             req.keep_alive());
    } else if (target == "/dictionary") {
      session->reply(respond(req, http::status::ok, dictionary_.text()));
    } else if (target == "/status") {
      session->reply(respond(req, http::status::ok, status()));
    } else if (target == "/history") {
      history(*session, req);
    } else {
      session->reply(staticFile(req));
    }
  } catch (const std::exception& e) {
    // A last guard: whatever went wrong with this request, the bridge keeps serving.
    countRefusal(http::status::internal_server_error);
    session->reply(respond(11, false, http::status::internal_server_error, errorBody(e.what())));
  }
}

Response Server::Impl::staticFile(const Request& req) const {
  const std::string_view target(req.target().data(), req.target().size());
  const auto file = readPageFile(target, options_.page_dir);
  if (!file) {
    return respond(req, http::status::not_found,
                   errorBody("no page file " + std::string(req.target())));
  }
  return respond(req, http::status::ok, file->body, file->type, file->policy);
}

void Server::Impl::join(PageSession& page) {
  page.send(std::make_shared<const std::string>(hello()), false);
  for (const Batch& b : feed_.history()) {
    page.send(b, false);
  }
}

std::string Server::Impl::hello() const {
  const bool replay = options_.replay_ended != nullptr;
  return jsonText(json{{"type", "hello"},
                       {"source", options_.source},
                       {"replay", replay},
                       {"replay_ended", replay && *options_.replay_ended},
                       {"token_required", !options_.token.empty()},
                       {"batch_period_ms", options_.batch_period_s * 1e3}});
}

ServerReport Server::Impl::report() const {
  const TransportCounts& t = transport_.counts();
  const CommandTracker::Counts& c = tracker_.counts();
  ServerReport r;
  r.pages = t.pages;
  r.dropped = t.dropped;
  r.refused = refused_;
  r.bad_requests = bad_requests_ + t.bad_requests;
  r.unavailable = unavailable_ + t.unavailable;
  r.evicted = t.evicted;
  r.commands_sent = commands_sent_;
  r.commands_answered = c.answered;
  r.commands_late = c.late;
  r.commands_unknown = c.unknown;
  r.commands_unsent = commands_unsent_;
  return r;
}

std::string Server::Impl::status() const {
  json counts = json::object();
  const auto c = feed_.counts();
  for (const Topic& t : kGroundTopics) {
    counts[topicName(t.id)] = c[static_cast<std::size_t>(t.id)];
  }
  const ServerReport r = report();
  return jsonText(json{{"source", options_.source},
                       {"replay", options_.replay_ended != nullptr},
                       {"token_required", !options_.token.empty()},
                       {"stream_token_required", access_->streamNeedsToken()},
                       {"messages", counts},
                       {"pages_open", transport_.openPages()},
                       {"pages_served", r.pages},
                       {"pages_dropped", r.dropped},
                       {"refused", r.refused},
                       {"bad_requests", r.bad_requests},
                       {"unavailable", r.unavailable},
                       {"evicted", r.evicted},
                       {"commands_sent", r.commands_sent},
                       {"commands_answered", r.commands_answered},
                       {"commands_late", r.commands_late},
                       {"commands_unknown", r.commands_unknown},
                       {"commands_unsent", r.commands_unsent},
                       {"commands_pending", tracker_.pending()}});
}

std::optional<Refusal> Server::Impl::commandRefusal(const Request& req) const {
  if (auto refused = access_->commandRefusal(fieldOf(req, http::field::authorization))) {
    return refused;
  }
  if (link_ == nullptr) {
    return Refusal{http::status::service_unavailable, "a replay has no bus: commands are refused"};
  }
  if (!isJson(fieldOf(req, http::field::content_type))) {
    return Refusal{http::status::unsupported_media_type,
                   "a command is sent as application/json (parameters such as charset allowed)"};
  }
  return tracker_.refusal();
}

void Server::Impl::command(const std::shared_ptr<HttpSession>& session, const Request& req) {
  auto refused = commandRefusal(req);
  const DecodedCommand decoded =
      refused ? DecodedCommand{} : decodeCommand(req.body(), dictionary_);
  if (!refused && !decoded.command) {
    refused = Refusal{http::status::bad_request, decoded.error};
  }
  if (refused) {
    refuse(*session, req, *refused, req.keep_alive());
    return;
  }
  CommandIn c = *decoded.command;
  c.seq = tracker_.nextSeq();
  feed_.noteCommand(c);
  if (!link_->send(c)) {
    ++commands_unsent_;
    session->reply(respond(req, http::status::service_unavailable,
                           errorBody("no FSW reads acs/command on this domain: command " +
                                     std::to_string(c.seq) + " not sent")));
    return;
  }
  ++commands_sent_;
  tracker_.await(c, [session, version = req.version(), keep_alive = req.keep_alive()](
                        http::status status, const json& body) {
    session->reply(respond(version, keep_alive, status, jsonText(body)));
  });
}

void Server::Impl::history(HttpSession& session, const Request& req) {
  if (auto refused = access_->historyRefusal(fieldOf(req, http::field::authorization))) {
    refuse(session, req, *refused, req.keep_alive());
    return;
  }
  const std::string_view target(req.target().data(), req.target().size());
  const std::size_t mark = target.find('?');
  std::string error;
  const auto query = parseHistoryQuery(
      mark == std::string_view::npos ? std::string_view() : target.substr(mark + 1), &error);
  if (!query) {
    refuse(session, req, {http::status::bad_request, error}, req.keep_alive());
    return;
  }
  session.reply(respond(req, http::status::ok, historyText(*query, feed_.query(*query))));
}

// ---- Server: the pimpl's face ----------------------------------------------------------------

Server::Server(const ServerOptions& options, const Dictionary& dictionary, Feed& feed)
    : impl_(std::make_unique<Impl>(options, dictionary, feed)) {}
Server::~Server() = default;
std::string Server::listen() { return impl_->listen(); }
std::uint16_t Server::port() const { return impl_->port(); }
void Server::setCommandLink(CommandLink* link) { impl_->setLink(link); }
void Server::deliver(const CommandResponse& response) { impl_->deliver(response); }
void Server::run(const volatile std::sig_atomic_t* stop) { impl_->run(stop); }
ServerReport Server::report() const { return impl_->report(); }

}  // namespace acs::ground
