// Boost.Beast lives in this one translation unit: it is template-heavy, and nothing else of
// the bridge needs to see it.
#include "acs/ground/server.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <deque>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "acs/ground/access.hpp"

namespace acs::ground {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using nlohmann::json;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;
using SteadyClock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kMaxHeader = 8192;
constexpr std::size_t kMaxPageMessage = 1024;  // the page sends nothing; anything is dropped
constexpr int kSendBuffer = 64 * 1024;         // [bytes] per page, in the kernel
constexpr auto kWriteTimeout = std::chrono::seconds(30);
// A connection has this long to bring a whole request (from its opening, or from the answer
// before): an idle or slow one gives its place up soon.
constexpr auto kRequestTimeout = std::chrono::seconds(5);
constexpr auto kLinger = std::chrono::seconds(2);
constexpr auto kFlushPeriod = std::chrono::seconds(1);
constexpr std::size_t kMaxUnanswered = 4096;  // commands of unknown outcome whose answer is awaited
// The page loads only its own files and talks only to its own origin; nobody may frame it.
constexpr const char* kPolicy =
    "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; "
    "connect-src 'self'; frame-ancestors 'none'";

// Client text may be anything: never let a byte that is not UTF-8 throw.
std::string text(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }
std::string errorBody(const std::string& message) { return text(json{{"error", message}}); }

Response respond(unsigned version, bool keep_alive, http::status status, std::string body,
                 const char* type = "application/json") {
  Response res{status, version};
  res.set(http::field::server, "acs-ground");
  res.set(http::field::content_type, type);
  res.set(http::field::cache_control, "no-cache");
  res.set("X-Content-Type-Options", "nosniff");
  res.set("X-Frame-Options", "DENY");
  res.set("Content-Security-Policy", kPolicy);
  res.keep_alive(keep_alive);
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

Response respond(const Request& req, http::status status, std::string body,
                 const char* type = "application/json") {
  return respond(req.version(), req.keep_alive(), status, std::move(body), type);
}

const char* mimeOf(const std::filesystem::path& p) {
  static const std::pair<const char*, const char*> types[] = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"}};
  const std::string ext = p.extension().string();
  for (const auto& [extension, type] : types) {
    if (ext == extension) {
      return type;
    }
  }
  return nullptr;
}

// The file a GET names inside the page folder, or nullopt: only plain names, no "..", no
// hidden files, no query.
std::optional<std::filesystem::path> pageFile(std::string_view target,
                                              const std::filesystem::path& root) {
  target = target.substr(0, target.find('?'));
  if (target.empty() || target[0] != '/') {
    return std::nullopt;
  }
  std::string rel(target.substr(1));
  if (rel.empty()) {
    rel = "index.html";
  }
  for (const char c : rel) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '-' || c == '/';
    if (!plain) {
      return std::nullopt;
    }
  }
  if (rel.find("//") != std::string::npos || rel[0] == '.' || rel.find("/.") != std::string::npos ||
      rel.back() == '/') {
    return std::nullopt;
  }
  return root / rel;
}

std::optional<std::string> readFile(const std::filesystem::path& p) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    return std::nullopt;
  }
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return in ? std::optional<std::string>(s.str()) : std::nullopt;
}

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
std::optional<Response> twiceGiven(const Request& req) {
  for (const http::field f : {http::field::host, http::field::origin, http::field::authorization,
                              http::field::content_type}) {
    if (req.count(f) > 1) {
      return respond(req.version(), false, http::status::bad_request,
                     errorBody("the header " + std::string(http::to_string(f)) +
                               " is given twice: give it once"));
    }
  }
  return std::nullopt;
}

double millisSince(SteadyClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - t0).count();
}

}  // namespace

class HttpSession;
class PageSession;

class Server::Impl {
 public:
  Impl(const ServerOptions& options, const Dictionary& dictionary, Feed& feed);

  std::string listen();
  void run(const volatile std::sig_atomic_t* stop);
  void route(const std::shared_ptr<HttpSession>& session, Request&& req);
  void onResponse(const CommandResponse& r);
  std::optional<std::string> pageRefusal(const std::string& client) const;
  void join(const std::shared_ptr<PageSession>& page);
  void countDropped() { ++report_.dropped; }
  //! Counts a request turned away by its kind: not allowed (401, 403), no room or no bus
  //! (503), or not a request the bridge serves (any other).
  void countRefusal(http::status status);
  std::size_t backlog() const { return options_.client_backlog; }
  std::uint16_t port() const { return options_.port; }
  void setLink(CommandLink* link) { link_ = link; }
  //! From any thread: handled on the server's.
  void deliver(const CommandResponse& r) {
    net::post(io_, [this, r] { onResponse(r); });
  }
  ServerReport report() const { return report_; }

 private:
  net::io_context io_{1};  // first member: it outlives every session and timer below
  ServerOptions options_;
  const Dictionary& dictionary_;
  Feed& feed_;
  CommandLink* link_ = nullptr;
  ServerReport report_;

  struct Pending {
    std::shared_ptr<HttpSession> session;
    unsigned version;
    bool keep_alive;
    CommandIn command;
    std::unique_ptr<net::steady_timer> timer;
    SteadyClock::time_point sent;
  };
  void accept();
  void admit(tcp::socket socket);
  bool evictWaiting(const std::string* client);
  void tick();
  void shutdown();
  std::optional<Response> refusal(const Request& req, bool needs_origin);
  std::optional<std::pair<http::status, std::string>> commandRefusal(const Request& req) const;
  void command(const std::shared_ptr<HttpSession>& session, const Request& req);
  void awaitResponse(const std::shared_ptr<HttpSession>& session, const Request& req,
                     const CommandIn& c);
  void answer(std::uint32_t seq, http::status status, const json& body);
  Response staticFile(const Request& req) const;
  std::string status() const;
  std::string hello() const;

  tcp::acceptor acceptor_{io_};
  net::steady_timer ticker_{io_};
  const volatile std::sig_atomic_t* stop_ = nullptr;
  std::vector<std::weak_ptr<PageSession>> pages_;
  std::vector<std::weak_ptr<HttpSession>> connections_;
  std::optional<Access> access_;  //!< once the port is known
  std::map<std::uint32_t, Pending> pending_;
  std::set<std::uint32_t> unanswered_;  //!< answered OUTCOME_UNKNOWN, no answer since
  std::uint32_t next_seq_;
  SteadyClock::time_point last_flush_ = SteadyClock::now();
  bool replay_end_sent_ = false;
  bool stopping_ = false;
};

// ---- A page's WebSocket: hello, history, then every live batch -----------------------------

class PageSession : public std::enable_shared_from_this<PageSession> {
 public:
  PageSession(tcp::socket&& socket, Server::Impl& server, std::string client)
      : ws_(std::move(socket)), server_(server), client_(std::move(client)) {}

  //! protocol: the subprotocol to answer with (the token's, when the stream needs it).
  void accept(Request&& req, const std::string& protocol) {
    request_ = std::move(req);  // kept until the handshake is done
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator([protocol](websocket::response_type& res) {
      res.set(http::field::server, "acs-ground");
      if (!protocol.empty()) {
        res.set(http::field::sec_websocket_protocol, protocol);
      }
    }));
    ws_.read_message_max(kMaxPageMessage);
    // A small kernel buffer: a page that stops reading is seen lagging in seconds, not after
    // megabytes, and costs little meanwhile.
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().set_option(
        net::socket_base::send_buffer_size(kSendBuffer), ec);
    ws_.async_accept(request_, [self = shared_from_this()](beast::error_code ec) {
      if (!ec) {
        self->server_.join(self);
        self->read();
      }
    });
  }

  //! Queues a text; a page more than the backlog of live batches behind is dropped.
  void send(const Batch& text, bool live) {
    if (closed_) {
      return;
    }
    if (live && live_queued_ >= server_.backlog()) {
      server_.countDropped();
      close();
      return;
    }
    queue_.emplace_back(text, live);
    live_queued_ += live ? 1 : 0;
    if (!writing_) {
      write();
    }
  }

  void close() {
    closed_ = true;
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().close(ec);
  }
  bool closed() const { return closed_; }
  const std::string& client() const { return client_; }

 private:
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        self->closed_ = true;
        return;
      }
      self->in_.consume(self->in_.size());
      self->read();
    });
  }

  void write() {
    writing_ = true;
    ws_.text(true);
    ws_.async_write(net::buffer(*queue_.front().first),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      self->live_queued_ -= self->queue_.front().second ? 1 : 0;
                      self->queue_.pop_front();
                      self->writing_ = false;
                      if (ec) {
                        self->closed_ = true;
                      } else if (!self->queue_.empty() && !self->closed_) {
                        self->write();
                      }
                    });
  }

  websocket::stream<beast::tcp_stream> ws_;
  Server::Impl& server_;
  std::string client_;  //!< the remote address
  Request request_;
  beast::flat_buffer in_;
  std::deque<std::pair<Batch, bool>> queue_;  //!< texts to send, each live or not
  std::size_t live_queued_ = 0;
  bool writing_ = false;
  bool closed_ = false;
};

// ---- One HTTP connection: requests in turn, each answered once -----------------------------

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, Server::Impl& server, std::string client)
      : stream_(std::move(socket)), server_(server), client_(std::move(client)) {}

  void read() {
    parser_.emplace();
    parser_->header_limit(kMaxHeader);
    parser_->body_limit(kMaxCommandBody);
    waiting_ = true;
    waiting_since_ = SteadyClock::now();
    stream_.expires_after(kRequestTimeout);
    http::async_read(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->onRead(ec); });
  }

  void reply(Response&& res) {
    auto shared = std::make_shared<Response>(std::move(res));
    stream_.expires_after(kWriteTimeout);
    http::async_write(stream_, *shared,
                      [self = shared_from_this(), shared](beast::error_code ec, std::size_t) {
                        if (ec || !shared->keep_alive()) {
                          self->close();
                        } else {
                          self->read();
                        }
                      });
  }

  void upgrade(Request&& req, const std::string& protocol) {
    stream_.expires_never();  // the WebSocket keeps its own timeouts
    closed_ = true;           // the connection is the page's now
    std::make_shared<PageSession>(stream_.release_socket(), server_, client_)
        ->accept(std::move(req), protocol);
  }

  //! Waiting for a request (none begun, or one not yet whole), and since when.
  bool waiting() const { return waiting_ && !closed_; }
  SteadyClock::time_point waitingSince() const { return waiting_since_; }
  bool closed() const { return closed_; }
  const std::string& client() const { return client_; }
  //! Gives the place up to a newer connection: closed at once, nothing answered.
  void evict() {
    closed_ = true;
    beast::error_code ec;
    stream_.socket().close(ec);
  }

  //! Ends the connection: what the client still sends is read and dropped for a moment, so
  //! that the close does not reset the connection before the client has read the answer.
  void close() {
    closed_ = true;
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.expires_after(kLinger);
    drain();
  }

 private:
  void drain() {
    stream_.async_read_some(net::buffer(discard_),
                            [self = shared_from_this()](beast::error_code ec, std::size_t) {
                              if (ec) {
                                self->stream_.close();
                              } else {
                                self->drain();
                              }
                            });
  }

  void onRead(beast::error_code ec) {
    waiting_ = false;
    if (ec == http::error::body_limit) {
      server_.countRefusal(http::status::payload_too_large);
      reply(respond(
          11, false, http::status::payload_too_large,
          errorBody("a request body is at most " + std::to_string(kMaxCommandBody) + " bytes")));
      return;
    }
    if (ec == http::error::header_limit) {
      server_.countRefusal(http::status::request_header_fields_too_large);
      reply(respond(
          11, false, http::status::request_header_fields_too_large,
          errorBody("request headers are at most " + std::to_string(kMaxHeader) + " bytes")));
      return;
    }
    if (ec && ec.category() == http::make_error_code(http::error::end_of_stream).category() &&
        ec != http::error::end_of_stream && ec != http::error::partial_message) {
      server_.countRefusal(http::status::bad_request);
      reply(respond(11, false, http::status::bad_request,
                    errorBody("malformed HTTP request: " + ec.message())));
      return;
    }
    if (ec) {
      close();  // closed, reset or idle: nothing to answer
      return;
    }
    server_.route(shared_from_this(), parser_->release());
  }

  beast::tcp_stream stream_;
  Server::Impl& server_;
  std::string client_;  //!< the remote address
  bool waiting_ = false;
  bool closed_ = false;
  SteadyClock::time_point waiting_since_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::array<char, 4096> discard_{};
};

// ---- The server ----------------------------------------------------------------------------

Server::Impl::Impl(const ServerOptions& options, const Dictionary& dictionary, Feed& feed)
    : options_(options),
      dictionary_(dictionary),
      feed_(feed),
      // Sequence numbers from the wall clock in ms (modulo 2^32, 49.7 days): a restarted
      // bridge, or a second one, never reuses a recent one unless it sent more than one
      // command per millisecond since it started.
      next_seq_(static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                               std::chrono::system_clock::now().time_since_epoch())
                                               .count())) {}

std::string Server::Impl::listen() {
  beast::error_code ec;
  const net::ip::address address = net::ip::make_address(options_.listen, ec);
  if (ec) {
    return "--listen " + options_.listen + " is not an IP address";
  }
  const tcp::endpoint endpoint(address, options_.port);
  acceptor_.open(endpoint.protocol(), ec);
  if (!ec) {
    acceptor_.set_option(net::socket_base::reuse_address(true), ec);
    acceptor_.bind(endpoint, ec);
  }
  if (!ec) {
    acceptor_.listen(net::socket_base::max_listen_connections, ec);
  }
  if (ec) {
    return "cannot listen on " + options_.listen + ":" + std::to_string(options_.port) + ": " +
           ec.message();
  }
  options_.port = acceptor_.local_endpoint().port();
  access_.emplace(options_.listen, options_.port, options_.origins, options_.token);
  return {};
}

void Server::Impl::run(const volatile std::sig_atomic_t* stop) {
  stop_ = stop;
  accept();
  tick();
  io_.run();
}

void Server::Impl::accept() {
  acceptor_.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (stopping_) {
      return;
    }
    if (!ec) {
      admit(std::move(socket));
    }
    accept();
  });
}

// Every connection gets a place: at a client's cap, or the bridge's, the oldest connection
// waiting for a request (of that client, or of the client with the most) gives its place up.
// Only when all are busy answering is the new one closed; a page or a command being answered
// is never pushed out.
void Server::Impl::admit(tcp::socket socket) {
  beast::error_code ec;
  const std::string client = socket.remote_endpoint(ec).address().to_string();
  if (ec) {
    return;
  }
  connections_.erase(std::remove_if(connections_.begin(), connections_.end(),
                                    [](const auto& w) {
                                      const auto c = w.lock();
                                      return !c || c->closed();
                                    }),
                     connections_.end());
  std::map<std::string, std::size_t> per_client;
  for (const auto& w : connections_) {
    ++per_client[w.lock()->client()];
  }
  bool room = true;
  if (per_client[client] >= options_.max_connections_per_client) {
    room = evictWaiting(&client);
  } else if (connections_.size() >= options_.max_connections) {
    const auto most =
        std::max_element(per_client.begin(), per_client.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    room = evictWaiting(&most->first) || evictWaiting(nullptr);
  }
  if (!room) {
    ++report_.unavailable;
    return;  // the socket closes as it goes out of scope
  }
  auto session = std::make_shared<HttpSession>(std::move(socket), *this, client);
  connections_.push_back(session);
  session->read();
}

bool Server::Impl::evictWaiting(const std::string* client) {
  std::shared_ptr<HttpSession> oldest;
  for (const auto& w : connections_) {
    const auto c = w.lock();
    if (c && c->waiting() && (client == nullptr || c->client() == *client) &&
        (!oldest || c->waitingSince() < oldest->waitingSince())) {
      oldest = c;
    }
  }
  if (oldest) {
    oldest->evict();
    ++report_.evicted;
  }
  return oldest != nullptr;
}

void Server::Impl::tick() {
  if (*stop_ != 0) {
    shutdown();
    return;
  }
  pages_.erase(std::remove_if(pages_.begin(), pages_.end(),
                              [](const auto& w) {
                                const auto p = w.lock();
                                return !p || p->closed();
                              }),
               pages_.end());
  std::vector<Batch> out;
  if (Batch b = feed_.takeBatch()) {
    out.push_back(b);
  }
  if (options_.replay_ended != nullptr && *options_.replay_ended && !replay_end_sent_) {
    replay_end_sent_ = true;
    out.push_back(std::make_shared<const std::string>(R"({"type":"replay_end"})"));
  }
  for (const Batch& b : out) {
    for (const auto& w : pages_) {
      if (const auto p = w.lock()) {
        p->send(b, true);
      }
    }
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
  stopping_ = true;
  beast::error_code ec;
  acceptor_.close(ec);
  io_.stop();
}

// 403 for a foreign Host (DNS rebinding) or, where it matters, a foreign Origin.
std::optional<Response> Server::Impl::refusal(const Request& req, bool needs_origin) {
  std::string why;
  const std::string_view host = fieldOf(req, http::field::host);
  const std::string_view origin = fieldOf(req, http::field::origin);
  if (!access_->hostAllowed(host)) {
    why = "Host \"" + std::string(host) +
          "\" is not this bridge's address (DNS rebinding guard); open " + access_->pageOrigin() +
          "/";
  } else if (needs_origin && !access_->originAllowed(origin)) {
    why = "Origin \"" + std::string(origin) +
          "\" is not this bridge's page: commands and the stream are for " + access_->pageOrigin() +
          " only";
  }
  if (why.empty()) {
    return std::nullopt;
  }
  countRefusal(http::status::forbidden);
  return respond(req.version(), false, http::status::forbidden, errorBody(why));
}

void Server::Impl::countRefusal(http::status status) {
  if (status == http::status::unauthorized || status == http::status::forbidden) {
    ++report_.refused;
  } else if (status == http::status::service_unavailable) {
    ++report_.unavailable;
  } else {
    ++report_.bad_requests;
  }
}

void Server::Impl::route(const std::shared_ptr<HttpSession>& session, Request&& req) {
  try {
    const bool upgrade = websocket::is_upgrade(req);
    const bool post = req.method() == http::verb::post;
    if (auto twice = twiceGiven(req)) {
      countRefusal(http::status::bad_request);
      session->reply(std::move(*twice));
      return;
    }
    if (auto refused = refusal(req, upgrade || post)) {
      session->reply(std::move(*refused));
      return;
    }
    const std::string target(req.target().substr(0, req.target().find('?')));
    if (upgrade && target == "/ws") {
      const std::string_view offered = fieldOf(req, http::field::sec_websocket_protocol);
      if (!access_->streamAuthorized(offered)) {
        countRefusal(http::status::unauthorized);
        session->reply(respond(req.version(), false, http::status::unauthorized,
                               errorBody("off loopback the stream, too, needs this bridge's "
                                         "token (the page sends it as the WebSocket subprotocol "
                                         "acs-token.HEX)")));
        return;
      }
      if (const auto full = pageRefusal(session->client())) {
        countRefusal(http::status::service_unavailable);
        session->reply(respond(req, http::status::service_unavailable, errorBody(*full)));
        return;
      }
      session->upgrade(std::move(req), access_->streamProtocol(offered));
    } else if (post && target == "/command") {
      command(session, req);
    } else if (req.method() != http::verb::get) {
      countRefusal(http::status::method_not_allowed);
      session->reply(respond(req, http::status::method_not_allowed,
                             errorBody("only GET, and POST /command, are served")));
    } else if (target == "/dictionary") {
      session->reply(respond(req, http::status::ok, dictionary_.text()));
    } else if (target == "/status") {
      session->reply(respond(req, http::status::ok, status()));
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
  const auto file =
      pageFile(std::string_view(req.target().data(), req.target().size()), options_.page_dir);
  const char* type = file ? mimeOf(*file) : nullptr;
  const auto body = type != nullptr ? readFile(*file) : std::nullopt;
  if (!body) {
    return respond(req, http::status::not_found,
                   errorBody("no page file " + std::string(req.target())));
  }
  return respond(req, http::status::ok, *body, type);
}

// None when the client may open one more page, else why not.
std::optional<std::string> Server::Impl::pageRefusal(const std::string& client) const {
  std::size_t open = 0;
  std::size_t own = 0;
  for (const auto& w : pages_) {
    const auto p = w.lock();
    if (p && !p->closed()) {
      ++open;
      own += p->client() == client ? 1 : 0;
    }
  }
  if (own >= options_.max_pages_per_client) {
    return client + " has " + std::to_string(own) + " pages open, the most one address may";
  }
  if (open >= options_.max_pages) {
    return "too many pages open (at most " + std::to_string(options_.max_pages) + ")";
  }
  return std::nullopt;
}

void Server::Impl::join(const std::shared_ptr<PageSession>& page) {
  ++report_.pages;
  page->send(std::make_shared<const std::string>(hello()), false);
  for (const Batch& b : feed_.history()) {
    page->send(b, false);
  }
  pages_.push_back(page);
}

std::string Server::Impl::hello() const {
  const bool replay = options_.replay_ended != nullptr;
  return text(json{{"type", "hello"},
                   {"source", options_.source},
                   {"replay", replay},
                   {"replay_ended", replay && *options_.replay_ended},
                   {"token_required", !options_.token.empty()},
                   {"batch_period_ms", options_.batch_period_s * 1e3}});
}

std::string Server::Impl::status() const {
  json counts = json::object();
  const auto c = feed_.counts();
  for (const Topic& t : kGroundTopics) {
    counts[topicName(t.id)] = c[static_cast<std::size_t>(t.id)];
  }
  std::size_t open = 0;
  for (const auto& w : pages_) {
    const auto p = w.lock();
    open += p && !p->closed() ? 1 : 0;
  }
  return text(json{{"source", options_.source},
                   {"replay", options_.replay_ended != nullptr},
                   {"token_required", !options_.token.empty()},
                   {"stream_token_required", access_->streamNeedsToken()},
                   {"messages", counts},
                   {"pages_open", open},
                   {"pages_served", report_.pages},
                   {"pages_dropped", report_.dropped},
                   {"refused", report_.refused},
                   {"bad_requests", report_.bad_requests},
                   {"unavailable", report_.unavailable},
                   {"evicted", report_.evicted},
                   {"commands_sent", report_.commands_sent},
                   {"commands_answered", report_.commands_answered},
                   {"commands_late", report_.commands_late},
                   {"commands_unknown", report_.commands_unknown},
                   {"commands_unsent", report_.commands_unsent},
                   {"commands_pending", pending_.size()}});
}

std::optional<std::pair<http::status, std::string>> Server::Impl::commandRefusal(
    const Request& req) const {
  using Refusal = std::pair<http::status, std::string>;
  if (!access_->authorized(fieldOf(req, http::field::authorization))) {
    return Refusal{http::status::unauthorized,
                   "this bridge takes commands only with its token (Authorization: Bearer …)"};
  }
  if (link_ == nullptr) {
    return Refusal{http::status::service_unavailable, "a replay has no bus: commands are refused"};
  }
  if (!isJson(fieldOf(req, http::field::content_type))) {
    return Refusal{http::status::unsupported_media_type,
                   "a command is sent as application/json (parameters such as charset allowed)"};
  }
  if (pending_.size() >= options_.max_pending_commands) {
    return Refusal{http::status::service_unavailable,
                   std::to_string(pending_.size()) + " commands await their answers; retry later"};
  }
  return std::nullopt;
}

void Server::Impl::command(const std::shared_ptr<HttpSession>& session, const Request& req) {
  auto refused = commandRefusal(req);
  const DecodedCommand decoded =
      refused ? DecodedCommand{} : decodeCommand(req.body(), dictionary_);
  if (!refused && !decoded.command) {
    refused = {http::status::bad_request, decoded.error};
  }
  if (refused) {
    countRefusal(refused->first);
    session->reply(respond(req, refused->first, errorBody(refused->second)));
    return;
  }
  CommandIn c = *decoded.command;
  c.seq = next_seq_++;
  feed_.noteCommand(c);
  if (!link_->send(c)) {
    ++report_.commands_unsent;
    session->reply(respond(req, http::status::service_unavailable,
                           errorBody("no FSW reads acs/command on this domain: command " +
                                     std::to_string(c.seq) + " not sent")));
    return;
  }
  ++report_.commands_sent;
  awaitResponse(session, req, c);
}

// The answer comes with the response (onResponse) or, after the timeout, as OUTCOME_UNKNOWN:
// the FSW may have applied the command and its answer be on its way.
void Server::Impl::awaitResponse(const std::shared_ptr<HttpSession>& session, const Request& req,
                                 const CommandIn& c) {
  auto timer = std::make_unique<net::steady_timer>(io_);
  timer->expires_after(std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(options_.command_timeout_s)));
  timer->async_wait([this, seq = c.seq](beast::error_code ec) {
    if (ec || pending_.count(seq) == 0) {
      return;
    }
    ++report_.commands_unknown;
    if (unanswered_.size() >= kMaxUnanswered) {
      unanswered_.erase(unanswered_.begin());  // still unknown, no longer awaited
    }
    unanswered_.insert(seq);
    std::ostringstream why;
    why << "no answer within " << options_.command_timeout_s
        << " s: the FSW may have applied it or not; not re-sent; an answer that comes later "
           "is streamed to the pages and counted late";
    answer(seq, http::status::gateway_timeout,
           {{"status", "OUTCOME_UNKNOWN"}, {"reason", why.str()}});
  });
  pending_.emplace(c.seq, Pending{session, req.version(), req.keep_alive(), c, std::move(timer),
                                  SteadyClock::now()});
}

void Server::Impl::answer(std::uint32_t seq, http::status status, const json& extra) {
  auto it = pending_.find(seq);
  Pending& p = it->second;
  json body = {{"seq", seq},
               {"opcode", p.command.opcode},
               {"command", commandJson(p.command, dictionary_)},
               {"round_trip_ms", millisSince(p.sent)}};
  body.update(extra);
  p.session->reply(respond(p.version, p.keep_alive, status, text(body)));
  pending_.erase(it);
}

void Server::Impl::onResponse(const CommandResponse& r) {
  const auto it = pending_.find(r.seq);
  if (it == pending_.end()) {
    // Not ours, or late: the stream shows it to the pages either way.
    if (unanswered_.erase(r.seq) > 0) {
      --report_.commands_unknown;
      ++report_.commands_late;
    }
    return;
  }
  ++report_.commands_answered;
  it->second.timer->cancel();
  answer(r.seq, http::status::ok, responseJson(r, &it->second.command, dictionary_));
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
