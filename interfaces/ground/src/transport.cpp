// Boost.Beast lives in the transport and the server that composes it: it is template-heavy,
// and nothing else of the bridge needs to see it.
#include "transport.hpp"

#include <algorithm>
#include <map>

#include "acs/ground/command.hpp"

namespace acs::ground {

namespace {

constexpr std::size_t kMaxHeader = 8192;
constexpr std::size_t kMaxPageMessage = 1024;  // the page sends nothing; anything is dropped
constexpr int kSendBuffer = 64 * 1024;         // [bytes] per page, in the kernel
constexpr auto kWriteTimeout = std::chrono::seconds(30);
// A connection has this long to bring a whole request (from its opening, or from the answer
// before): an idle or slow one gives its place up soon.
constexpr auto kRequestTimeout = std::chrono::seconds(5);
constexpr auto kLinger = std::chrono::seconds(2);

// The transport's own refusals, before there is a request to route.
Response refusal(http::status status, const std::string& message) {
  return respond(11, false, status, errorBody(message));
}

}  // namespace

std::string jsonText(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}
std::string errorBody(const std::string& message) { return jsonText({{"error", message}}); }

Response respond(unsigned version, bool keep_alive, http::status status, std::string body,
                 const char* type, const char* policy) {
  Response res{status, version};
  res.set(http::field::server, "acs-ground");
  res.set(http::field::content_type, type);
  res.set(http::field::cache_control, "no-cache");
  res.set("X-Content-Type-Options", "nosniff");
  res.set("X-Frame-Options", "DENY");
  res.set("Content-Security-Policy", policy);
  res.keep_alive(keep_alive);
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

Response respond(const Request& req, http::status status, std::string body, const char* type,
                 const char* policy) {
  return respond(req.version(), req.keep_alive(), status, std::move(body), type, policy);
}

// ---- PageSession ---------------------------------------------------------------------------

PageSession::PageSession(tcp::socket&& socket, Transport& transport, std::string client)
    : ws_(std::move(socket)), transport_(transport), client_(std::move(client)) {}

void PageSession::accept(Request&& req, const std::string& protocol) {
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
  beast::get_lowest_layer(ws_).socket().set_option(net::socket_base::send_buffer_size(kSendBuffer),
                                                   ec);
  ws_.async_accept(request_, [self = shared_from_this()](beast::error_code ec) {
    if (!ec) {
      self->transport_.join(self);
      self->read();
    }
  });
}

void PageSession::send(const Batch& text, bool live) {
  if (closed_) {
    return;
  }
  if (live && live_queued_ >= transport_.backlog()) {
    transport_.countDropped();
    close();
    return;
  }
  queue_.emplace_back(text, live);
  live_queued_ += live ? 1 : 0;
  if (!writing_) {
    write();
  }
}

void PageSession::close() {
  closed_ = true;
  beast::error_code ec;
  beast::get_lowest_layer(ws_).socket().close(ec);
}

void PageSession::read() {
  ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (ec) {
      self->closed_ = true;
      return;
    }
    self->in_.consume(self->in_.size());
    self->read();
  });
}

void PageSession::write() {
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

// ---- HttpSession ---------------------------------------------------------------------------

HttpSession::HttpSession(tcp::socket&& socket, Transport& transport, std::string client)
    : stream_(std::move(socket)), transport_(transport), client_(std::move(client)) {}

void HttpSession::read() {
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

void HttpSession::reply(Response&& res) {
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

void HttpSession::upgrade(Request&& req, const std::string& protocol) {
  stream_.expires_never();  // the WebSocket keeps its own timeouts
  closed_ = true;           // the connection is the page's now
  std::make_shared<PageSession>(stream_.release_socket(), transport_, client_)
      ->accept(std::move(req), protocol);
}

void HttpSession::evict() {
  closed_ = true;
  beast::error_code ec;
  stream_.socket().close(ec);
}

void HttpSession::close() {
  closed_ = true;
  beast::error_code ec;
  stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  stream_.expires_after(kLinger);
  drain();
}

void HttpSession::drain() {
  stream_.async_read_some(net::buffer(discard_),
                          [self = shared_from_this()](beast::error_code ec, std::size_t) {
                            if (ec) {
                              self->stream_.close();
                            } else {
                              self->drain();
                            }
                          });
}

void HttpSession::onRead(beast::error_code ec) {
  waiting_ = false;
  if (ec == http::error::body_limit) {
    transport_.countBadRequest();
    reply(refusal(http::status::payload_too_large,
                  "a request body is at most " + std::to_string(kMaxCommandBody) + " bytes"));
    return;
  }
  if (ec == http::error::header_limit) {
    transport_.countBadRequest();
    reply(refusal(http::status::request_header_fields_too_large,
                  "request headers are at most " + std::to_string(kMaxHeader) + " bytes"));
    return;
  }
  if (ec && ec.category() == http::make_error_code(http::error::end_of_stream).category() &&
      ec != http::error::end_of_stream && ec != http::error::partial_message) {
    transport_.countBadRequest();
    reply(refusal(http::status::bad_request, "malformed HTTP request: " + ec.message()));
    return;
  }
  if (ec) {
    close();  // closed, reset or idle: nothing to answer
    return;
  }
  transport_.route(shared_from_this(), parser_->release());
}

// ---- Transport -----------------------------------------------------------------------------

Transport::Transport(net::io_context& io, const TransportLimits& limits, Route route, Join join)
    : limits_(limits), route_(std::move(route)), join_(std::move(join)), acceptor_(io) {}

std::string Transport::listen(const std::string& address, std::uint16_t port) {
  beast::error_code ec;
  const net::ip::address ip = net::ip::make_address(address, ec);
  if (ec) {
    return "--listen " + address + " is not an IP address";
  }
  const tcp::endpoint endpoint(ip, port);
  acceptor_.open(endpoint.protocol(), ec);
  if (!ec) {
    acceptor_.set_option(net::socket_base::reuse_address(true), ec);
    acceptor_.bind(endpoint, ec);
  }
  if (!ec) {
    acceptor_.listen(net::socket_base::max_listen_connections, ec);
  }
  if (ec) {
    return "cannot listen on " + address + ":" + std::to_string(port) + ": " + ec.message();
  }
  port_ = acceptor_.local_endpoint().port();
  return {};
}

void Transport::start() { accept(); }

void Transport::stop() {
  stopping_ = true;
  beast::error_code ec;
  acceptor_.close(ec);
}

void Transport::accept() {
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
void Transport::admit(tcp::socket socket) {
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
  if (per_client[client] >= limits_.max_connections_per_client) {
    room = evictWaiting(&client);
  } else if (connections_.size() >= limits_.max_connections) {
    const auto most =
        std::max_element(per_client.begin(), per_client.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    room = evictWaiting(&most->first) || evictWaiting(nullptr);
  }
  if (!room) {
    ++counts_.unavailable;
    return;  // the socket closes as it goes out of scope
  }
  auto session = std::make_shared<HttpSession>(std::move(socket), *this, client);
  connections_.push_back(session);
  session->read();
}

bool Transport::evictWaiting(const std::string* client) {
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
    ++counts_.evicted;
  }
  return oldest != nullptr;
}

std::optional<std::string> Transport::pageRefusal(const std::string& client) const {
  std::size_t open = 0;
  std::size_t own = 0;
  for (const auto& w : pages_) {
    const auto p = w.lock();
    if (p && !p->closed()) {
      ++open;
      own += p->client() == client ? 1 : 0;
    }
  }
  if (own >= limits_.max_pages_per_client) {
    return client + " has " + std::to_string(own) + " pages open, the most one address may";
  }
  if (open >= limits_.max_pages) {
    return "too many pages open (at most " + std::to_string(limits_.max_pages) + ")";
  }
  return std::nullopt;
}

void Transport::join(const std::shared_ptr<PageSession>& page) {
  ++counts_.pages;
  join_(*page);
  prunePages();
  pages_.push_back(page);
}

void Transport::prunePages() {
  pages_.erase(std::remove_if(pages_.begin(), pages_.end(),
                              [](const auto& w) {
                                const auto p = w.lock();
                                return !p || p->closed();
                              }),
               pages_.end());
}

void Transport::broadcast(const Batch& batch) {
  prunePages();
  for (const auto& w : pages_) {
    if (const auto p = w.lock()) {
      p->send(batch, true);
    }
  }
}

std::size_t Transport::openPages() const {
  std::size_t open = 0;
  for (const auto& w : pages_) {
    const auto p = w.lock();
    open += p && !p->closed() ? 1 : 0;
  }
  return open;
}

}  // namespace acs::ground
