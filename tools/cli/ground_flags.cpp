#include "ground_flags.hpp"

#include <fstream>

#include "acs/ground/access.hpp"
#include "bus_options.hpp"

namespace acs::tools {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMinToken = 16;
constexpr std::size_t kMaxToken = 256;

// http://HOST[:PORT] and nothing more: the form a browser sends in Origin.
bool isOrigin(const std::string& v) {
  const std::string scheme = "http://";
  if (v.rfind(scheme, 0) != 0 || v.size() == scheme.size() || v.size() > 255) {
    return false;
  }
  for (std::size_t i = scheme.size(); i < v.size(); ++i) {
    const char c = v[i];
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == ':';
    if (!ok) {
      return false;
    }
  }
  return true;
}

// The token: the file's first line, printable ASCII without spaces, 16-256 characters.
std::string readToken(const std::string& path, std::string& token) {
  std::ifstream in(path);
  if (!in) {
    return "--token-file " + path + " cannot be read";
  }
  std::getline(in, token);
  while (!token.empty() && (token.back() == '\r' || token.back() == ' ')) {
    token.pop_back();
  }
  bool printable = true;
  for (const char c : token) {
    printable = printable && c > ' ' && c < 127;
  }
  if (!printable || token.size() < kMinToken || token.size() > kMaxToken) {
    return "--token-file " + path + ": the first line must be a token of " +
           std::to_string(kMinToken) + "-" + std::to_string(kMaxToken) +
           " printable characters without spaces";
  }
  return {};
}

}  // namespace

void addGroundFlags(CLI::App& app, GroundFlags& f) {
  ground::ServerOptions& s = f.options.server;
  addParticipantFlags(app, f.bus);
  app.add_option("--listen", s.listen,
                 "IPv4 address to serve the page on; another than loopback needs --token-file")
      ->check(ipv4Address())
      ->capture_default_str();
  app.add_option("--port", s.port, "TCP port (0: any free one, printed)")
      ->check(wholeNumberIn(0, 65535))
      ->capture_default_str();
  app.add_option("--page-dir", f.page_dir, "The page's folder (default: the build's)");
  app.add_option("--dictionary", f.dictionary,
                 "Command dictionary JSON (acs-dictionary's output; default: the page "
                 "folder's dictionary.json, written by the build)");
  app.add_option("--record", f.record,
                 "Record every topic to this MCAP file, which must not exist (nor FILE.partial)")
      ->check(CLI::Validator(
          [](std::string& v) {
            return v.empty() ? "an empty name: give the MCAP file to write" : std::string();
          },
          "FILE"));
  app.add_option("--replay", f.replay, "Serve this MCAP recording instead of the bus")
      ->check(CLI::ExistingFile);
  app.add_option("--replay-speed", f.options.replay_speed, "Replay pace, times the recorded")
      ->check(numberIn(0.1, 100.0, true))
      ->capture_default_str();
  app.add_option("--token-file", f.token_file,
                 "File whose first line is the token every command must carry "
                 "(Authorization: Bearer TOKEN)")
      ->check(CLI::ExistingFile);
  app.add_option("--origin", s.origins,
                 "A further origin the page is opened from, http://HOST[:PORT] (repeatable)")
      ->check(CLI::Validator(
          [](std::string& v) {
            return isOrigin(v) ? std::string() : "'" + v + "' is not http://HOST[:PORT]";
          },
          "URL"));
  app.add_option("--history-s", f.options.feed.history_s,
                 "Seconds of state and telemetry a page opened late is sent")
      ->check(numberIn(1.0, 3600.0, true))
      ->capture_default_str();
  app.add_option("--command-timeout-s", s.command_timeout_s,
                 "Wait for a command's response, then answer OUTCOME_UNKNOWN (a later answer is "
                 "counted late)")
      ->check(numberIn(0.1, 60.0, true))
      ->capture_default_str();
}

std::string finishGroundFlags(GroundFlags& f) {
  ground::GroundOptions& o = f.options;
  if (!f.replay.empty() && !f.record.empty()) {
    return "--record and --replay exclude each other (a replay has no bus to record)";
  }
  if (!ground::isLoopback(o.server.listen) && f.token_file.empty()) {
    return "--listen " + o.server.listen +
           " is not a loopback address: give --token-file FILE, whose token every command "
           "must then carry";
  }
  if (!f.token_file.empty()) {
    if (std::string e = readToken(f.token_file, o.server.token); !e.empty()) {
      return e;
    }
  }
  o.bus = busOptions(f.bus, "acs-ground");
  o.server.page_dir = f.page_dir.empty() ? std::string(ACS_CONSOLE_PAGE_DIR) : f.page_dir;
  o.dictionary =
      f.dictionary.empty() ? o.server.page_dir / "dictionary.json" : fs::path(f.dictionary);
  if (!f.record.empty()) {
    o.record = f.record;
  }
  if (!f.replay.empty()) {
    o.replay = f.replay;
  }
  return {};
}

}  // namespace acs::tools
