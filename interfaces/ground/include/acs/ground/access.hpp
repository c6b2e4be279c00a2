// Who may use the bridge (interfaces/ICD.md, "Ground console: HTTP"): the names its page
// reaches it by (Host, the DNS rebinding guard), the origins the page is served from
// (Origin), and the token. Every rule is an exact comparison of whole values; a request that
// breaks one is refused with its HTTP status and a reason that says what is allowed.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>  // before Beast's status header, which needs it whole
#include <string>
#include <string_view>
#include <vector>

#include <boost/beast/http/status.hpp>

namespace acs::ground {

//! A request turned away: its status and the reason (one line), the answer's "error".
struct Refusal {
  boost::beast::http::status status;
  std::string reason;
};

class Access {
 public:
  //! The listen address and port, further origins of the page (http://HOST[:PORT]) and the
  //! token ("" for none).
  Access(const std::string& listen, std::uint16_t port, const std::vector<std::string>& origins,
         std::string token);

  //! The Host header is the listen address with its port (also localhost:PORT on loopback;
  //! without the port for port 80) or the host of a further origin.
  bool hostAllowed(std::string_view host) const;
  //! The Origin header is http:// and an allowed host, or a further origin.
  bool originAllowed(std::string_view origin) const;
  //! Authorization is "Bearer TOKEN", compared in constant time; true when no token is set.
  bool authorized(std::string_view authorization) const;
  bool tokenRequired() const { return !token_.empty(); }
  //! Off loopback the stream, too, is for token holders only.
  bool streamNeedsToken() const { return tokenRequired() && !loopback_; }
  //! A browser cannot set headers on a WebSocket: the page offers the token as the
  //! subprotocol acs-token.HEX (HEX: the token's bytes in lower-case hex) among the
  //! comma-separated offers of Sec-WebSocket-Protocol. True when it is there or not needed.
  bool streamAuthorized(std::string_view offered) const;
  //! The offer to answer with: the token's when offered rightly, else "".
  std::string streamProtocol(std::string_view offered) const;
  //! The page's own origin, for messages ("http://127.0.0.1:8080").
  const std::string& pageOrigin() const { return origins_.front(); }

  //! 403 for a foreign Host (DNS rebinding) or, where it matters (commands, the stream), a
  //! foreign Origin.
  std::optional<Refusal> requestRefusal(std::string_view host, std::string_view origin,
                                        bool needs_origin) const;
  //! 401 for a stream that needs the token and was not offered it.
  std::optional<Refusal> streamRefusal(std::string_view offered) const;
  //! 401 for a history query without the token (Authorization) where the stream needs it:
  //! the history is the stream's past.
  std::optional<Refusal> historyRefusal(std::string_view authorization) const;
  //! 401 for a command without the token (Authorization).
  std::optional<Refusal> commandRefusal(std::string_view authorization) const;

 private:
  std::vector<std::string> hosts_;
  std::vector<std::string> origins_;
  std::string token_;
  std::string token_protocol_;  //!< acs-token.HEX, or "" without a token
  bool loopback_;
};

//! 127.0.0.0/8, given in dotted form.
bool isLoopback(const std::string& address);

}  // namespace acs::ground
