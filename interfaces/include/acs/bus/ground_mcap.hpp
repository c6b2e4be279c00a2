// A small writer and reader of MCAP, the robotics log format that Foxglove and other tools
// read (interfaces/ICD.md, "Ground console: recordings"). The writer makes uncompressed,
// unchunked files: header, schemas, channels, messages, then a summary (schemas, channels,
// statistics, their offsets) with the CRCs of the data and the summary. The reader takes any
// file whose chunks, if any, are uncompressed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace acs::bus {

//! CRC-32 (IEEE 802.3, as MCAP and zlib), continued from crc over the next bytes.
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

class McapWriter {
 public:
  //! Opens PATH.partial; close() renames it to PATH. Check ok() and error().
  McapWriter(std::filesystem::path path, const std::string& library);
  //! Closes the file properly if close() was not called.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  bool ok() const { return error_.empty(); }
  //! "cannot write PATH: reason", empty while all is well.
  const std::string& error() const { return error_; }
  const std::filesystem::path& path() const { return path_; }

  //! A JSON Schema (encoding "jsonschema") and a channel of JSON messages on it.
  std::uint16_t addSchema(const std::string& name, const std::string& schema);
  std::uint16_t addChannel(std::uint16_t schema, const std::string& topic);
  //! One message; times in ns since the Unix epoch.
  void write(std::uint16_t channel, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::string_view json);
  void flush();
  //! Writes the data end, the summary and the footer, and renames the file into place.
  bool close();

  std::uint64_t messages() const { return message_count_; }
  std::uint64_t bytes() const { return offset_; }

 private:
  struct Schema {
    std::uint16_t id;
    std::string name;
    std::string data;
  };
  struct Channel {
    std::uint16_t id;
    std::uint16_t schema;
    std::string topic;
    std::uint32_t sequence = 0;
    std::uint64_t messages = 0;
  };
  void put(std::string_view bytes);
  void record(std::uint8_t opcode, const std::string& content);
  void check();

  std::filesystem::path path_;
  std::filesystem::path partial_;
  std::ofstream out_;
  std::string error_;
  bool closed_ = false;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  std::uint32_t summary_crc_ = 0;
  bool in_summary_ = false;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::uint64_t message_count_ = 0;
  std::uint64_t first_ns_ = 0;
  std::uint64_t last_ns_ = 0;
};

struct McapMessage {
  std::string topic;
  std::string encoding;  //!< the channel's message encoding ("json" for ours)
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::string data;
};

class McapReader {
 public:
  //! Opens PATH and reads its magic and header; check ok() and error().
  explicit McapReader(const std::filesystem::path& path);

  bool ok() const { return error_.empty(); }
  //! "PATH: what is wrong (at byte N)", empty while all is well.
  const std::string& error() const { return error_; }

  //! The next message of the data section; nullopt at its end or on an error (see ok()).
  std::optional<McapMessage> next();

 private:
  struct Channel {
    std::string topic;
    std::string encoding;
  };
  bool readRecord(std::uint8_t& opcode, std::string& content);
  bool handle(std::uint8_t opcode, const std::string& content, bool in_chunk);
  bool handleChunk(const std::string& content);
  bool fail(const std::string& what);

  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
  std::string error_;
  bool done_ = false;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<McapMessage> pending_;  //!< messages of the chunk being read, in file order
  std::size_t next_pending_ = 0;
};

}  // namespace acs::bus
