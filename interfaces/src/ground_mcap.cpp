#include "acs/bus/ground_mcap.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <system_error>

namespace acs::bus {

namespace fs = std::filesystem;

namespace {

// MCAP format version 0 (https://mcap.dev/spec): magic, record opcodes.
constexpr std::string_view kMagic("\x89MCAP0\r\n", 8);
enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};
constexpr std::uint64_t kMaxRecord = 1ULL << 30;  // a larger record is refused, not allocated

std::array<std::uint32_t, 256> crcTable() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) {
      c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
    }
    t[i] = c;
  }
  return t;
}

// Little-endian fields, as MCAP stores them.
template <class T>
void putLe(std::string& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFFU));
  }
}
void putString(std::string& out, std::string_view s) {
  putLe<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

struct Cursor {
  std::string_view bytes;
  std::size_t at = 0;
  bool ok = true;

  template <class T>
  T le() {
    if (bytes.size() - at < sizeof(T)) {
      ok = false;
      return T{};
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
    }
    at += sizeof(T);
    return static_cast<T>(v);
  }
  std::string_view take(std::uint64_t n) {
    if (!ok || bytes.size() - at < n) {
      ok = false;
      return {};
    }
    const std::string_view s = bytes.substr(at, static_cast<std::size_t>(n));
    at += static_cast<std::size_t>(n);
    return s;
  }
  std::string string() { return std::string(take(le<std::uint32_t>())); }
  std::string_view rest() { return take(bytes.size() - at); }
};

}  // namespace

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> table = crcTable();
  std::uint32_t c = crc ^ 0xFFFFFFFFU;
  for (const char b : bytes) {
    c = table[(c ^ static_cast<unsigned char>(b)) & 0xFFU] ^ (c >> 8);
  }
  return c ^ 0xFFFFFFFFU;
}

// ---- Writer ---------------------------------------------------------------------------------

McapWriter::McapWriter(fs::path path, const std::string& library)
    : path_(std::move(path)), partial_(path_.string() + ".partial") {
  std::error_code ec;
  if (fs::is_directory(path_, ec)) {
    error_ = "cannot write " + path_.string() + ": it is a folder";
    return;
  }
  errno = 0;
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  put(kMagic);
  std::string header;
  putString(header, "");  // profile: none (JSON messages with JSON Schemas need none)
  putString(header, library);
  record(kHeader, header);
  check();
}

McapWriter::~McapWriter() { close(); }

void McapWriter::put(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  offset_ += bytes.size();
  std::uint32_t& crc = in_summary_ ? summary_crc_ : data_crc_;
  crc = crc32(bytes, crc);
}

void McapWriter::record(std::uint8_t opcode, const std::string& content) {
  std::string prefix(1, static_cast<char>(opcode));
  putLe<std::uint64_t>(prefix, content.size());
  put(prefix);
  put(content);
}

void McapWriter::check() {
  if (error_.empty() && !out_) {
    error_ = "cannot write " + partial_.string() + ": " +
             (errno != 0 ? std::strerror(errno) : "write failed");
  }
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& schema) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);  // 0 means "no schema"
  schemas_.push_back(Schema{id, name, schema});
  std::string c;
  putLe<std::uint16_t>(c, id);
  putString(c, name);
  putString(c, "jsonschema");
  putString(c, schema);
  record(kSchema, c);
  check();
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema, const std::string& topic) {
  const auto id = static_cast<std::uint16_t>(channels_.size());
  channels_.push_back(Channel{id, schema, topic});
  std::string c;
  putLe<std::uint16_t>(c, id);
  putLe<std::uint16_t>(c, schema);
  putString(c, topic);
  putString(c, "json");
  putLe<std::uint32_t>(c, 0);  // metadata: an empty map
  record(kChannel, c);
  check();
  return id;
}

void McapWriter::write(std::uint16_t channel, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::string_view json) {
  if (!ok() || closed_ || channel >= channels_.size()) {
    return;
  }
  Channel& ch = channels_[channel];
  std::string c;
  putLe<std::uint16_t>(c, channel);
  putLe<std::uint32_t>(c, ch.sequence++);
  putLe<std::uint64_t>(c, log_time_ns);
  putLe<std::uint64_t>(c, publish_time_ns);
  c.append(json);
  record(kMessage, c);
  ++ch.messages;
  first_ns_ = message_count_ == 0 ? log_time_ns : std::min(first_ns_, log_time_ns);
  last_ns_ = std::max(last_ns_, log_time_ns);
  ++message_count_;
  check();
}

void McapWriter::flush() {
  out_.flush();
  check();
}

bool McapWriter::close() {
  if (closed_) {
    return ok();
  }
  closed_ = true;
  std::string end;
  putLe<std::uint32_t>(end, data_crc_);
  record(kDataEnd, end);
  in_summary_ = true;
  const std::uint64_t summary_start = offset_;
  // The summary repeats the schemas and channels and gives the statistics; each group's
  // place is listed in a summary offset.
  struct Group {
    std::uint8_t opcode;
    std::uint64_t start;
    std::uint64_t length;
  };
  std::vector<Group> groups;
  const auto group = [&](std::uint8_t opcode, const auto& emit) {
    const std::uint64_t start = offset_;
    emit();
    groups.push_back(Group{opcode, start, offset_ - start});
  };
  group(kSchema, [&] {
    for (const Schema& s : schemas_) {
      std::string c;
      putLe<std::uint16_t>(c, s.id);
      putString(c, s.name);
      putString(c, "jsonschema");
      putString(c, s.data);
      record(kSchema, c);
    }
  });
  group(kChannel, [&] {
    for (const Channel& ch : channels_) {
      std::string c;
      putLe<std::uint16_t>(c, ch.id);
      putLe<std::uint16_t>(c, ch.schema);
      putString(c, ch.topic);
      putString(c, "json");
      putLe<std::uint32_t>(c, 0);
      record(kChannel, c);
    }
  });
  group(kStatistics, [&] {
    std::string c;
    putLe<std::uint64_t>(c, message_count_);
    putLe<std::uint16_t>(c, static_cast<std::uint16_t>(schemas_.size()));
    putLe<std::uint32_t>(c, static_cast<std::uint32_t>(channels_.size()));
    putLe<std::uint32_t>(c, 0);  // attachments
    putLe<std::uint32_t>(c, 0);  // metadata
    putLe<std::uint32_t>(c, 0);  // chunks
    putLe<std::uint64_t>(c, first_ns_);
    putLe<std::uint64_t>(c, last_ns_);
    std::string counts;
    for (const Channel& ch : channels_) {
      putLe<std::uint16_t>(counts, ch.id);
      putLe<std::uint64_t>(counts, ch.messages);
    }
    putString(c, counts);
    record(kStatistics, c);
  });
  const std::uint64_t summary_offset_start = offset_;
  for (const Group& g : groups) {
    std::string c(1, static_cast<char>(g.opcode));
    putLe<std::uint64_t>(c, g.start);
    putLe<std::uint64_t>(c, g.length);
    record(kSummaryOffset, c);
  }
  // The summary CRC runs from the summary's start through the footer's offsets.
  std::string footer(1, static_cast<char>(kFooter));
  putLe<std::uint64_t>(footer, 8 + 8 + 4);
  putLe<std::uint64_t>(footer, summary_start);
  putLe<std::uint64_t>(footer, summary_offset_start);
  put(footer);
  std::string crc;
  putLe<std::uint32_t>(crc, summary_crc_);
  put(crc);
  put(kMagic);
  out_.close();
  check();
  std::error_code ec;
  if (ok()) {
    fs::rename(partial_, path_, ec);
    if (ec) {
      error_ = "cannot write " + path_.string() + ": " + ec.message();
    }
  }
  return ok();
}

// ---- Reader ---------------------------------------------------------------------------------

McapReader::McapReader(const fs::path& path) : path_(path.string()) {
  std::error_code ec;
  size_ = fs::file_size(path, ec);
  if (ec) {
    fail("cannot read: " + ec.message());
    return;
  }
  in_.open(path, std::ios::binary);
  std::string magic(kMagic.size(), '\0');
  if (!in_ || !in_.read(magic.data(), static_cast<std::streamsize>(magic.size())) ||
      magic != kMagic) {
    fail("not an MCAP file (no MCAP magic at its start)");
    return;
  }
  offset_ = magic.size();
  std::uint8_t opcode = 0;
  std::string content;
  if (!readRecord(opcode, content) || opcode != kHeader) {
    fail("not an MCAP file (no header record after the magic)");
  }
}

bool McapReader::fail(const std::string& what) {
  if (error_.empty()) {
    error_ = path_ + ": " + what + " (at byte " + std::to_string(offset_) + ")";
  }
  done_ = true;
  return false;
}

bool McapReader::readRecord(std::uint8_t& opcode, std::string& content) {
  if (!ok() || offset_ == size_) {
    done_ = true;  // a file cut at a record boundary (a crashed recording) simply ends
    return false;
  }
  char prefix[9];
  if (size_ - offset_ < sizeof prefix || !in_.read(prefix, sizeof prefix)) {
    return fail("truncated record");
  }
  Cursor c{std::string_view(prefix, sizeof prefix)};
  opcode = c.le<std::uint8_t>();
  const auto length = c.le<std::uint64_t>();
  if (length > size_ - offset_ - sizeof prefix || length > kMaxRecord) {
    return fail("truncated record: its length " + std::to_string(length) +
                " runs past the end of the file");
  }
  content.resize(static_cast<std::size_t>(length));
  if (!in_.read(content.data(), static_cast<std::streamsize>(length))) {
    return fail("truncated record");
  }
  offset_ += sizeof prefix + length;
  return true;
}

bool McapReader::handle(std::uint8_t opcode, const std::string& content, bool in_chunk) {
  Cursor c{content};
  switch (opcode) {
    case kChannel: {
      const auto id = c.le<std::uint16_t>();
      c.le<std::uint16_t>();  // schema: the topic says which type it is
      Channel ch{c.string(), c.string()};
      if (!c.ok) {
        return fail("malformed channel record");
      }
      channels_[id] = ch;
      return true;
    }
    case kMessage: {
      McapMessage m;
      const auto channel = c.le<std::uint16_t>();
      m.sequence = c.le<std::uint32_t>();
      m.log_time_ns = c.le<std::uint64_t>();
      m.publish_time_ns = c.le<std::uint64_t>();
      m.data = std::string(c.rest());
      const auto it = channels_.find(channel);
      if (!c.ok || it == channels_.end()) {
        return fail(c.ok ? "message on channel " + std::to_string(channel) + " before its channel"
                         : "malformed message record");
      }
      m.topic = it->second.topic;
      m.encoding = it->second.encoding;
      pending_.push_back(std::move(m));
      return true;
    }
    case kChunk:
      return in_chunk ? fail("a chunk inside a chunk") : handleChunk(content);
    case kDataEnd:
    case kFooter:
      done_ = true;
      return true;
    default:
      return true;  // schemas, indexes, attachments, metadata: not needed to replay
  }
}

bool McapReader::handleChunk(const std::string& content) {
  Cursor c{content};
  c.le<std::uint64_t>();  // message start time
  c.le<std::uint64_t>();  // message end time
  c.le<std::uint64_t>();  // uncompressed size
  c.le<std::uint32_t>();  // uncompressed CRC
  const std::string compression = c.string();
  const std::string_view records = c.take(c.le<std::uint64_t>());
  if (!c.ok) {
    return fail("malformed chunk record");
  }
  if (!compression.empty()) {
    return fail("a " + compression + " chunk: this reader takes uncompressed files only");
  }
  Cursor r{records};
  while (r.ok && r.at < records.size()) {
    const auto opcode = r.le<std::uint8_t>();
    const std::string inner(r.take(r.le<std::uint64_t>()));
    if (!r.ok) {
      return fail("malformed record inside a chunk");
    }
    if (!handle(opcode, inner, true)) {
      return false;
    }
  }
  return true;
}

std::optional<McapMessage> McapReader::next() {
  while (next_pending_ == pending_.size()) {
    pending_.clear();
    next_pending_ = 0;
    std::uint8_t opcode = 0;
    std::string content;
    if (done_ || !readRecord(opcode, content) || !handle(opcode, content, false)) {
      return std::nullopt;
    }
  }
  return std::move(pending_[next_pending_++]);
}

}  // namespace acs::bus
