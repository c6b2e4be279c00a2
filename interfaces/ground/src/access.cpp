#include "acs/ground/access.hpp"

#include <algorithm>

namespace acs::ground {

namespace {

bool sameSecret(std::string_view a, std::string_view b) {
  unsigned diff = a.size() == b.size() ? 0U : 1U;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    diff |= static_cast<unsigned>(a[i] ^ b[i]);
  }
  return diff == 0;
}

bool among(const std::vector<std::string>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

bool isLoopback(const std::string& address) { return address.rfind("127.", 0) == 0; }

Access::Access(const std::string& listen, std::uint16_t port,
               const std::vector<std::string>& origins, std::string token)
    : token_(std::move(token)), loopback_(isLoopback(listen)) {
  if (!token_.empty()) {
    constexpr std::string_view kHex = "0123456789abcdef";
    token_protocol_ = "acs-token.";
    for (const unsigned char c : token_) {
      token_protocol_ += kHex[c >> 4];
      token_protocol_ += kHex[c & 0xFU];
    }
  }
  const std::string suffix = ":" + std::to_string(port);
  std::vector<std::string> names{listen};
  if (loopback_) {
    names.emplace_back("localhost");
  }
  for (const std::string& n : names) {
    hosts_.push_back(n + suffix);
    if (port == 80) {  // a browser omits port 80
      hosts_.push_back(n);
    }
  }
  for (const std::string& h : hosts_) {
    origins_.push_back("http://" + h);
  }
  for (const std::string& o : origins) {
    origins_.push_back(o);
    hosts_.push_back(o.substr(o.find("://") + 3));
  }
}

bool Access::hostAllowed(std::string_view host) const { return among(hosts_, host); }

bool Access::originAllowed(std::string_view origin) const { return among(origins_, origin); }

bool Access::authorized(std::string_view authorization) const {
  constexpr std::string_view bearer = "Bearer ";
  return token_.empty() || (authorization.substr(0, bearer.size()) == bearer &&
                            sameSecret(authorization.substr(bearer.size()), token_));
}

std::string Access::streamProtocol(std::string_view offered) const {
  while (!token_protocol_.empty() && !offered.empty()) {
    const std::size_t comma = offered.find(',');
    std::string_view offer = offered.substr(0, comma);
    offer.remove_prefix(std::min(offer.find_first_not_of(" \t"), offer.size()));
    offer = offer.substr(0, offer.find_last_not_of(" \t") + 1);
    if (sameSecret(offer, token_protocol_)) {
      return token_protocol_;
    }
    offered = comma == std::string_view::npos ? std::string_view() : offered.substr(comma + 1);
  }
  return {};
}

bool Access::streamAuthorized(std::string_view offered) const {
  return !streamNeedsToken() || !streamProtocol(offered).empty();
}

std::optional<Refusal> Access::requestRefusal(std::string_view host, std::string_view origin,
                                              bool needs_origin) const {
  if (!hostAllowed(host)) {
    return Refusal{boost::beast::http::status::forbidden,
                   "Host \"" + std::string(host) +
                       "\" is not this bridge's address (DNS rebinding guard); open " +
                       pageOrigin() + "/"};
  }
  if (needs_origin && !originAllowed(origin)) {
    return Refusal{boost::beast::http::status::forbidden,
                   "Origin \"" + std::string(origin) +
                       "\" is not this bridge's page: commands and the stream are for " +
                       pageOrigin() + " only"};
  }
  return std::nullopt;
}

std::optional<Refusal> Access::streamRefusal(std::string_view offered) const {
  if (streamAuthorized(offered)) {
    return std::nullopt;
  }
  return Refusal{boost::beast::http::status::unauthorized,
                 "off loopback the stream, too, needs this bridge's token (the page sends it as "
                 "the WebSocket subprotocol acs-token.HEX)"};
}

std::optional<Refusal> Access::historyRefusal(std::string_view authorization) const {
  if (!streamNeedsToken() || authorized(authorization)) {
    return std::nullopt;
  }
  return Refusal{boost::beast::http::status::unauthorized,
                 "off loopback the history, like the stream, needs this bridge's token "
                 "(Authorization: Bearer …)"};
}

std::optional<Refusal> Access::commandRefusal(std::string_view authorization) const {
  if (authorized(authorization)) {
    return std::nullopt;
  }
  return Refusal{boost::beast::http::status::unauthorized,
                 "this bridge takes commands only with its token (Authorization: Bearer …)"};
}

}  // namespace acs::ground
