// The server's transport (Boost.Beast, inside the library only): the listener, which gives
// every connection a place within the limits, HTTP sessions that read requests in turn and
// answer each once within their timeouts, and the pages' WebSocket sessions with their
// backlog. What a request means is the caller's: the transport hands it on whole.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "acs/ground/feed.hpp"
#include "acs/ground/page_files.hpp"

namespace acs::ground {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;
using SteadyClock = std::chrono::steady_clock;

//! Client text may be anything: a byte that is not UTF-8 is replaced, never thrown on.
std::string jsonText(const nlohmann::json& j);
//! {"error": message}, the body of every refusal.
std::string errorBody(const std::string& message);

//! A response with the bridge's own headers (server name, no caching, no sniffing, no framing,
//! the content security policy: the page's unless a page file names another).
Response respond(unsigned version, bool keep_alive, http::status status, std::string body,
                 const char* type = "application/json", const char* policy = kPagePolicy);
Response respond(const Request& req, http::status status, std::string body,
                 const char* type = "application/json", const char* policy = kPagePolicy);

struct TransportLimits {
  std::size_t client_backlog;  //!< live batches a page may lag before it is dropped
  std::size_t max_pages;
  std::size_t max_pages_per_client;
  std::size_t max_connections;
  std::size_t max_connections_per_client;
};

//! What the transport did on its own: the server's report adds its own counts to these.
struct TransportCounts {
  std::uint64_t pages = 0;         //!< WebSocket sessions opened
  std::uint64_t dropped = 0;       //!< pages dropped for lagging
  std::uint64_t bad_requests = 0;  //!< too large or malformed (413, 431, 400)
  std::uint64_t unavailable = 0;   //!< connections turned away for want of room
  std::uint64_t evicted = 0;       //!< connections waiting for a request, closed for a newer
};

class Transport;

// ---- A page's WebSocket: what the transport queues to it, then every live batch -----------

class PageSession : public std::enable_shared_from_this<PageSession> {
 public:
  PageSession(tcp::socket&& socket, Transport& transport, std::string client);

  //! protocol: the subprotocol to answer with (the token's, when the stream needs it).
  void accept(Request&& req, const std::string& protocol);
  //! Queues a text; a page more than the backlog of live batches behind is dropped.
  void send(const Batch& text, bool live);
  void close();
  bool closed() const { return closed_; }
  const std::string& client() const { return client_; }

 private:
  void read();
  void write();

  websocket::stream<beast::tcp_stream> ws_;
  Transport& transport_;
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
  HttpSession(tcp::socket&& socket, Transport& transport, std::string client);

  void read();
  void reply(Response&& res);
  //! The connection becomes a page's WebSocket.
  void upgrade(Request&& req, const std::string& protocol);

  //! Waiting for a request (none begun, or one not yet whole), and since when.
  bool waiting() const { return waiting_ && !closed_; }
  SteadyClock::time_point waitingSince() const { return waiting_since_; }
  bool closed() const { return closed_; }
  const std::string& client() const { return client_; }
  //! Gives the place up to a newer connection: closed at once, nothing answered.
  void evict();
  //! Ends the connection: what the client still sends is read and dropped for a moment, so
  //! that the close does not reset the connection before the client has read the answer.
  void close();

 private:
  void drain();
  void onRead(beast::error_code ec);

  beast::tcp_stream stream_;
  Transport& transport_;
  std::string client_;  //!< the remote address
  bool waiting_ = false;
  bool closed_ = false;
  SteadyClock::time_point waiting_since_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::array<char, 4096> discard_{};
};

// ---- The listener and the open pages --------------------------------------------------------

class Transport {
 public:
  //! Every whole request, to be answered once on its session (reply or upgrade).
  using Route = std::function<void(const std::shared_ptr<HttpSession>&, Request&&)>;
  //! What a page gets first, once its handshake is done.
  using Join = std::function<void(PageSession&)>;

  Transport(net::io_context& io, const TransportLimits& limits, Route route, Join join);

  //! Binds the address; "" or why not (one line).
  std::string listen(const std::string& address, std::uint16_t port);
  //! The port listened on (the one chosen when 0 was asked for).
  std::uint16_t port() const { return port_; }
  //! Accepts connections until stop().
  void start();
  void stop();

  //! None when the client may open one more page, else why not.
  std::optional<std::string> pageRefusal(const std::string& client) const;
  //! A live batch to every open page.
  void broadcast(const Batch& batch);
  std::size_t openPages() const;
  const TransportCounts& counts() const { return counts_; }

  // For the sessions.
  void route(const std::shared_ptr<HttpSession>& session, Request&& req) {
    route_(session, std::move(req));
  }
  void join(const std::shared_ptr<PageSession>& page);
  void countBadRequest() { ++counts_.bad_requests; }
  void countDropped() { ++counts_.dropped; }
  std::size_t backlog() const { return limits_.client_backlog; }

 private:
  void accept();
  void admit(tcp::socket socket);
  bool evictWaiting(const std::string* client);
  void prunePages();  //!< forgets the closed ones

  TransportLimits limits_;
  Route route_;
  Join join_;
  tcp::acceptor acceptor_;
  std::uint16_t port_ = 0;
  bool stopping_ = false;
  std::vector<std::weak_ptr<PageSession>> pages_;
  std::vector<std::weak_ptr<HttpSession>> connections_;
  TransportCounts counts_;
};

}  // namespace acs::ground
