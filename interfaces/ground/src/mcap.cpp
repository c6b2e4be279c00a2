#include "acs/ground/mcap.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace acs::ground {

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
constexpr std::size_t kBuffer = std::size_t{64} * 1024;  // [bytes] gathered before a write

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

// ---- Writer ---------------------------------------------------------------------------------

McapWriter::McapWriter(fs::path path, const std::string& library)
    : path_(std::move(path)), partial_(path_.string() + ".partial") {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path_, ec))) {
    existed_ = true;
    error_ = path_.string() + (fs::is_directory(path_, ec) ? " is a folder" : " exists") +
             ": a recording never replaces a file; name a new one";
    return;
  }
  // O_EXCL: two bridges never write one file, and a crashed one's stays as it was.
  fd_ = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    existed_ = errno == EEXIST;
    error_ = existed_ ? partial_.string() +
                            " exists: another bridge records to it, or one that crashed left it "
                            "(it stays readable); move it away or name a new file"
                      : "cannot write " + partial_.string() + ": " + std::strerror(errno);
    return;
  }
  put(kMagic);
  std::string header;
  putString(header, "");  // profile: none (JSON messages with JSON Schemas need none)
  putString(header, library);
  record(kHeader, header);
}

McapWriter::~McapWriter() { close(); }

void McapWriter::fail(const std::string& what, int error_number) {
  if (error_.empty()) {
    error_ = what + " " + partial_.string() + ": " +
             (error_number != 0 ? std::strerror(error_number) : "write failed");
  }
}

void McapWriter::put(std::string_view bytes) {
  if (fd_ < 0 || !ok()) {
    return;
  }
  buffer_.append(bytes);
  offset_ += bytes.size();
  (in_summary_ ? summary_crc_ : data_crc_).process_bytes(bytes.data(), bytes.size());
  if (buffer_.size() >= kBuffer) {
    drain();
  }
}

void McapWriter::drain() {
  std::size_t done = 0;
  while (done < buffer_.size() && ok()) {
    const std::string_view rest = std::string_view(buffer_).substr(done);
    const ssize_t n = ::write(fd_, rest.data(), rest.size());
    if (n < 0 && errno != EINTR) {
      fail("cannot write", errno);
    }
    done += n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  buffer_.clear();
}

void McapWriter::record(std::uint8_t opcode, const std::string& content) {
  std::string prefix(1, static_cast<char>(opcode));
  putLe<std::uint64_t>(prefix, content.size());
  put(prefix);
  put(content);
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& schema) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);  // 0: "no schema"
  std::string c;
  putLe<std::uint16_t>(c, id);
  putString(c, name);
  putString(c, "jsonschema");
  putString(c, schema);
  record(kSchema, c);
  schema_records_.push_back(std::move(c));
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema, const std::string& topic) {
  const auto id = static_cast<std::uint16_t>(channels_.size());
  std::string c;
  putLe<std::uint16_t>(c, id);
  putLe<std::uint16_t>(c, schema);
  putString(c, topic);
  putString(c, "json");
  putLe<std::uint32_t>(c, 0);  // metadata: an empty map
  record(kChannel, c);
  channels_.push_back(Channel{id, std::move(c)});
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
}

void McapWriter::flush() {
  if (fd_ >= 0) {
    drain();
  }
}

bool McapWriter::close() {
  if (closed_ || fd_ < 0) {
    closed_ = true;
    return ok();
  }
  closed_ = true;
  std::string end;
  putLe<std::uint32_t>(end, data_crc_.checksum());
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
    for (const std::string& s : schema_records_) {
      record(kSchema, s);
    }
  });
  group(kChannel, [&] {
    for (const Channel& ch : channels_) {
      record(kChannel, ch.record);
    }
  });
  group(kStatistics, [&] {
    std::string c;
    putLe<std::uint64_t>(c, message_count_);
    putLe<std::uint16_t>(c, static_cast<std::uint16_t>(schema_records_.size()));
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
  putLe<std::uint32_t>(crc, summary_crc_.checksum());
  put(crc);
  put(kMagic);
  drain();
  if (::close(fd_) != 0) {
    fail("cannot write", errno);
  }
  fd_ = -1;
  // A link, not a rename: a PATH made meanwhile is kept, and the recording stays in .partial.
  if (ok() && ::link(partial_.c_str(), path_.c_str()) != 0) {
    error_ = "cannot move " + partial_.string() + " to " + path_.string() + ": " +
             std::strerror(errno) + "; the recording stays in " + partial_.string();
  }
  if (ok()) {
    ::unlink(partial_.c_str());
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
  crc_.process_bytes(magic.data(), magic.size());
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
  crc_before_ = crc_;
  crc_.process_bytes(prefix, sizeof prefix);
  crc_.process_bytes(content.data(), content.size());
  record_start_ = offset_;
  offset_ += sizeof prefix + length;
  return true;
}

bool McapReader::handle(std::uint8_t opcode, const std::string& content, bool in_chunk) {
  Cursor c{content};
  switch (opcode) {
    case kSchema: {
      const auto id = c.le<std::uint16_t>();
      if (!c.ok) {
        return fail("malformed schema record");
      }
      schemas_[id] = content;
      return true;
    }
    case kChannel: {
      const auto id = c.le<std::uint16_t>();
      c.le<std::uint16_t>();  // schema: the topic says which type it is
      Channel ch{c.string(), c.string()};
      if (!c.ok) {
        return fail("malformed channel record");
      }
      channels_[id] = ch;
      channel_records_[id] = content;
      return true;
    }
    case kMessage: {
      McapMessage m;
      const auto channel = c.le<std::uint16_t>();
      m.sequence = c.le<std::uint32_t>();
      m.log_time_ns = c.le<std::uint64_t>();
      m.publish_time_ns = c.le<std::uint64_t>();
      m.data = std::string(c.rest());
      m.record_at = record_start_;
      const auto it = channels_.find(channel);
      if (!c.ok || it == channels_.end()) {
        return fail(c.ok ? "message on channel " + std::to_string(channel) + " before its channel"
                         : "malformed message record");
      }
      m.topic = it->second.topic;
      m.encoding = it->second.encoding;
      pending_.push_back(std::move(m));
      ++counts_[channel];
      ++messages_;
      return true;
    }
    case kChunk:
      return in_chunk ? fail("a chunk inside a chunk") : handleChunk(content);
    case kDataEnd:
      return in_chunk ? fail("a data end inside a chunk") : dataEnd(content);
    case kFooter:
      return fail("a footer before the data end record");
    default:
      return true;  // indexes, attachments, metadata: not needed to replay
  }
}

bool McapReader::handleChunk(const std::string& content) {
  Cursor c{content};
  c.le<std::uint64_t>();  // message start time
  c.le<std::uint64_t>();  // message end time
  c.le<std::uint64_t>();  // uncompressed size
  const auto crc = c.le<std::uint32_t>();
  const std::string compression = c.string();
  const std::string_view records = c.take(c.le<std::uint64_t>());
  if (!c.ok) {
    return fail("malformed chunk record");
  }
  if (!compression.empty()) {
    return fail("a " + compression + " chunk: this reader takes uncompressed files only");
  }
  boost::crc_32_type computed;
  computed.process_bytes(records.data(), records.size());
  if (crc != 0 && computed.checksum() != crc) {  // 0: the writer gave none
    return fail("the chunk record at byte " + std::to_string(record_start_) +
                " does not match its CRC: its records were changed after it was written");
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

// The data section's CRC covers every byte before the data end record.
bool McapReader::dataEnd(const std::string& content) {
  Cursor c{content};
  const auto crc = c.le<std::uint32_t>();
  if (!c.ok) {
    return fail("malformed data end record");
  }
  if (crc != 0 && crc_before_.checksum() != crc) {
    return fail("the data end record at byte " + std::to_string(record_start_) +
                " gives a CRC the data section does not have: a record before it was changed "
                "after it was written");
  }
  summary_start_ = offset_;
  crc_.reset();
  // The summary and the footer, read to their end: they say what the data section holds.
  std::uint8_t opcode = 0;
  std::string record;
  while (readRecord(opcode, record)) {
    if (opcode == kFooter) {
      return footer(record);
    }
    if (!summaryRecord(opcode, record)) {
      return false;
    }
  }
  return fail("the file ends after its data end without a footer");
}

bool McapReader::summaryRecord(std::uint8_t opcode, const std::string& content) {
  const std::string where = " at byte " + std::to_string(record_start_);
  Cursor c{content};
  switch (opcode) {
    case kSchema:
    case kChannel: {
      const auto id = c.le<std::uint16_t>();
      const auto& data = opcode == kSchema ? schemas_ : channel_records_;
      const auto it = data.find(id);
      if (!c.ok || it == data.end() || it->second != content) {
        return fail(std::string("the summary's ") + (opcode == kSchema ? "schema" : "channel") +
                    where + " is not the data section's");
      }
      return true;
    }
    case kStatistics:
      return statistics(content);
    case kSummaryOffset: {
      c.le<std::uint8_t>();
      const auto start = c.le<std::uint64_t>();
      const auto length = c.le<std::uint64_t>();
      if (!c.ok || start < summary_start_ || length > record_start_ - start) {
        return fail("the summary offset" + where + " points outside the summary");
      }
      summary_offset_start_ = summary_offset_start_ == 0 ? record_start_ : summary_offset_start_;
      return true;
    }
    case kMessage:
    case kChunk:
    case kDataEnd:
      return fail("a data record" + where + " after the data end");
    default:
      return true;  // indexes, attachments, metadata
  }
}

// The statistics' counts against what the data section held.
bool McapReader::statistics(const std::string& content) {
  const std::string where = " at byte " + std::to_string(record_start_);
  Cursor c{content};
  const auto messages = c.le<std::uint64_t>();
  c.le<std::uint16_t>();  // schemas
  const auto channels = c.le<std::uint32_t>();
  c.take(4 + 4 + 4 + 8 + 8);  // attachments, metadata, chunks, message start and end times
  Cursor counts{c.take(c.le<std::uint32_t>())};
  std::map<std::uint16_t, std::uint64_t> stated;
  while (counts.ok && counts.at < counts.bytes.size()) {
    const auto id = counts.le<std::uint16_t>();
    const auto n = counts.le<std::uint64_t>();
    if (n != 0) {
      stated[id] = n;
    }
  }
  if (!c.ok || !counts.ok) {
    return fail("malformed statistics record");
  }
  if (messages != messages_ || channels != channels_.size() || stated != counts_) {
    return fail("the statistics record" + where + " says " + std::to_string(messages) +
                " messages on " + std::to_string(channels) + " channels; the data section " +
                "holds " + std::to_string(messages_) + " on " + std::to_string(channels_.size()) +
                " (or other counts per channel)");
  }
  return true;
}

// The footer names where the summary and its offsets begin; the summary CRC runs from the
// summary's start through those two fields; the closing magic ends the file.
bool McapReader::footer(const std::string& content) {
  Cursor c{content};
  const auto summary_start = c.le<std::uint64_t>();
  const auto summary_offset_start = c.le<std::uint64_t>();
  const auto crc = c.le<std::uint32_t>();
  if (!c.ok || content.size() != 20) {
    return fail("malformed footer record");
  }
  const bool has_summary = record_start_ > summary_start_;
  if (summary_start != (has_summary ? summary_start_ : 0) ||
      summary_offset_start != summary_offset_start_) {
    return fail("the footer at byte " + std::to_string(record_start_) +
                " says the summary starts at " + std::to_string(summary_start) +
                " and its offsets at " + std::to_string(summary_offset_start) + "; they are at " +
                std::to_string(has_summary ? summary_start_ : 0) + " and " +
                std::to_string(summary_offset_start_));
  }
  boost::crc_32_type computed = crc_before_;
  std::string prefix(1, static_cast<char>(kFooter));
  putLe<std::uint64_t>(prefix, content.size());
  computed.process_bytes(prefix.data(), prefix.size());
  computed.process_bytes(content.data(), 16);
  if (crc != 0 && computed.checksum() != crc) {
    return fail("the footer at byte " + std::to_string(record_start_) +
                " gives a summary CRC the summary does not have: it was changed after it was "
                "written");
  }
  std::string magic(kMagic.size(), '\0');
  if (size_ - offset_ != kMagic.size() ||
      !in_.read(magic.data(), static_cast<std::streamsize>(magic.size())) || magic != kMagic) {
    return fail("the footer is not followed by the closing MCAP magic and the end of the file");
  }
  offset_ = size_;
  done_ = true;
  complete_ = true;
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

}  // namespace acs::ground
