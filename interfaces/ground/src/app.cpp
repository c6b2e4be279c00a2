#include "acs/ground/app.hpp"

#include <fstream>
#include <memory>
#include <sstream>

#include "acs/ground/bus.hpp"
#include "acs/ground/mcap.hpp"
#include "acs/ground/replay.hpp"

namespace acs::ground {

namespace {

std::optional<std::string> readText(const std::filesystem::path& path, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  std::string text(limit + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad() || (!in && !in.eof())) {
    return std::nullopt;
  }
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

std::string summaryOf(const Feed& feed, const ServerReport& r, const McapWriter* recorder) {
  std::ostringstream s;
  std::uint64_t total = 0;
  std::string topics;
  const auto counts = feed.counts();
  for (const Topic& t : kGroundTopics) {
    const std::uint64_t n = counts[static_cast<std::size_t>(t.id)];
    total += n;
    if (n > 0) {
      topics +=
          (topics.empty() ? "" : ", ") + std::string(topicName(t.id)) + " " + std::to_string(n);
    }
  }
  s << "stopped; " << total << " messages (" << (topics.empty() ? "none" : topics) << "); "
    << r.commands_sent << " commands sent, " << r.commands_answered << " answered, "
    << r.commands_late << " answered late, " << r.commands_unknown << " outcome unknown, "
    << r.commands_unsent << " not sent; " << r.pages << " pages served, " << r.dropped
    << " dropped for lagging; " << r.refused << " refused, " << r.bad_requests << " bad requests, "
    << r.unavailable << " unavailable (503)";
  if (recorder != nullptr) {
    s << "; recorded " << recorder->path().string() << " (" << recorder->messages() << " messages, "
      << recorder->bytes() << " bytes)";
  }
  return s.str();
}

// The dictionary, the page folder and a replay file, checked before anything starts: "" or
// the usage error (one line).
std::string loadInputs(const GroundOptions& o, std::optional<Dictionary>& dictionary,
                       std::uint64_t& replay_messages) {
  const std::optional<std::string> text = readText(o.dictionary, kMaxDictionary);
  if (!text) {
    return "cannot read the dictionary " + o.dictionary.string();
  }
  std::string error;
  dictionary = Dictionary::parse(*text, &error);
  if (!dictionary) {
    return o.dictionary.string() + ": " + error;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(o.server.page_dir / "index.html", ec)) {
    return "no index.html in the page folder " + o.server.page_dir.string();
  }
  return o.replay ? Replay::check(*o.replay, &replay_messages) : std::string();
}

}  // namespace

GroundOutcome runGround(const GroundOptions& o, const volatile std::sig_atomic_t* stop,
                        std::ostream& out) {
  std::optional<Dictionary> dictionary;
  std::uint64_t recorded_messages = 0;
  if (std::string e = loadInputs(o, dictionary, recorded_messages); !e.empty()) {
    return {GroundEnd::BadInput, e};
  }
  std::unique_ptr<McapWriter> recorder;
  if (o.record) {
    recorder = std::make_unique<McapWriter>(*o.record, "acs-ground");
    if (!recorder->ok()) {
      return {recorder->existed() ? GroundEnd::BadInput : GroundEnd::Failed, recorder->error()};
    }
  }
  Feed feed(*dictionary, o.feed, recorder.get());
  ServerOptions serverOptions = o.server;
  std::unique_ptr<Replay> replay;
  if (o.replay) {
    replay = std::make_unique<Replay>(*o.replay, feed, o.replay_speed);
    serverOptions.replay_ended = &replay->ended();
    serverOptions.source = "replay of " + o.replay->filename().string();
  } else {
    serverOptions.source = "bus domain " + std::to_string(o.bus.domain);
  }
  Server server(serverOptions, *dictionary, feed);
  if (std::string e = server.listen(); !e.empty()) {
    return {GroundEnd::Failed, e};
  }
  // The bus after the server: it is destroyed first, so no response reaches a dead server.
  std::unique_ptr<GroundBus> bus;
  if (!o.replay) {
    bus = std::make_unique<GroundBus>(o.bus, feed,
                                      [&server](const CommandResponse& r) { server.deliver(r); });
    if (!bus->ok()) {
      return {GroundEnd::Failed, bus->error()};
    }
    server.setCommandLink(bus.get());
  }
  out << "acs-ground: serving http://" << o.server.listen << ":" << server.port() << "/ ("
      << serverOptions.source
      << (o.replay ? ", " + std::to_string(recorded_messages) + " messages" : std::string())
      << (recorder ? "; recording to " + o.record->string() : std::string()) << ")" << std::endl;
  server.run(stop);
  bus.reset();
  replay.reset();
  const ServerReport report = server.report();
  if (recorder && !recorder->close()) {
    return {GroundEnd::Failed, recorder->error()};
  }
  return {GroundEnd::Stopped, summaryOf(feed, report, recorder.get())};
}

}  // namespace acs::ground
