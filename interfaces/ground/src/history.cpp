#include "acs/ground/history.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace acs::ground {

namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (c >= 'a' && c <= 'f') {
    return c - 'a' + 10;
  }
  if (c >= 'A' && c <= 'F') {
    return c - 'A' + 10;
  }
  return -1;
}

// A query part's %XX escapes decoded ('+' is a space, as forms send it); nullopt for a broken
// escape.
std::optional<std::string> percentDecoded(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%') {
      const int hi = i + 2 < text.size() ? hexDigit(text[i + 1]) : -1;
      const int lo = i + 2 < text.size() ? hexDigit(text[i + 2]) : -1;
      if (hi < 0 || lo < 0) {
        return std::nullopt;
      }
      out.push_back(static_cast<char>(hi * 16 + lo));
      i += 2;
    } else {
      out.push_back(text[i] == '+' ? ' ' : text[i]);
    }
  }
  return out;
}

// The whole text as a finite number, or nullopt.
std::optional<double> finiteNumber(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) != 0 ||
      text.find('\0') != std::string::npos) {
    return std::nullopt;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::string streamedNames() {
  std::string names;
  for (const Topic& t : kGroundTopics) {
    if (t.streamed) {
      names += (names.empty() ? "" : ", ") + std::string(t.name);
    }
  }
  return names;
}

// Applies one key=value of the query; "" or why not.
std::string apply(const std::string& key, const std::string& value, HistoryQuery& q) {
  if (key == "topic") {
    const std::optional<TopicId> id = topicByName(value);
    if (!id || !acs::bus::topic(*id).streamed) {
      return "topic \"" + value + "\" is not a streamed topic: one of " + streamedNames();
    }
    q.topic = *id;
  } else if (key == "start" || key == "end") {
    const std::optional<double> v = finiteNumber(value);
    if (!v) {
      return key + " \"" + value + "\" is not a finite number of ms since the Unix epoch";
    }
    (key == "start" ? q.start_ms : q.end_ms) = *v;
  } else if (key == "limit") {
    const std::optional<double> v = finiteNumber(value);
    if (!v || *v != std::floor(*v) || *v < 1 || *v > static_cast<double>(kMaxHistoryMessages)) {
      return "limit \"" + value + "\" is not a whole number in 1 … " +
             std::to_string(kMaxHistoryMessages);
    }
    q.limit = static_cast<std::size_t>(*v);
  } else {
    return "unknown key \"" + key + "\": the keys are topic, start, end and limit";
  }
  return {};
}

// A time for the answer: null when open (infinite) or absent.
std::string timeText(std::optional<double> ms) {
  return ms && std::isfinite(*ms) ? nlohmann::json(*ms).dump() : "null";
}

}  // namespace

std::optional<HistoryQuery> parseHistoryQuery(std::string_view query, std::string* error) {
  HistoryQuery q;
  std::vector<std::string> seen;
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view part = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view() : query.substr(amp + 1);
    const std::size_t eq = part.find('=');
    const auto key = percentDecoded(part.substr(0, eq));
    const auto value = eq == std::string_view::npos ? std::optional<std::string>()
                                                    : percentDecoded(part.substr(eq + 1));
    if (!key || !value) {
      *error = "\"" + std::string(part) + "\" is not key=value with %XX escapes";
      return std::nullopt;
    }
    if (std::find(seen.begin(), seen.end(), *key) != seen.end()) {
      *error = "the key " + *key + " is given twice: give it once";
      return std::nullopt;
    }
    seen.push_back(*key);
    if (std::string why = apply(*key, *value, q); !why.empty()) {
      *error = why;
      return std::nullopt;
    }
  }
  if (std::find(seen.begin(), seen.end(), "topic") == seen.end()) {
    *error = "no topic: give topic=NAME, one of " + streamedNames();
    return std::nullopt;
  }
  if (q.start_ms > q.end_ms) {
    *error = "start is after end: give start <= end";
    return std::nullopt;
  }
  return q;
}

std::string historyText(const HistoryQuery& query, const HistoryAnswer& answer) {
  std::size_t size = 256;
  for (const Batch& m : answer.messages) {
    size += m->size() + 1;
  }
  std::string text;
  text.reserve(size);
  text += R"({"topic":")" + std::string(topicName(query.topic)) + R"(","start":)" +
          timeText(query.start_ms) + R"(,"end":)" + timeText(query.end_ms) + R"(,"limit":)" +
          std::to_string(query.limit) + R"(,"truncated":)" + (answer.truncated ? "true" : "false") +
          R"(,"oldest":)" + timeText(answer.oldest_ms) + R"(,"newest":)" +
          timeText(answer.newest_ms) + R"(,"messages":[)";
  for (std::size_t i = 0; i < answer.messages.size(); ++i) {
    text += i == 0 ? "" : ",";
    text += *answer.messages[i];
  }
  text += "]}";
  return text;
}

}  // namespace acs::ground
