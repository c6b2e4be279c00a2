// A small writer and reader of MCAP, the robotics log format that Foxglove and other tools
// read (interfaces/ICD.md, "Ground console: recordings"). The writer makes uncompressed,
// unchunked files: header, schemas, channels, messages, then a summary (schemas, channels,
// statistics, their offsets) with the CRCs of the data and the summary. The reader takes any
// file whose chunks, if any, are uncompressed, and checks every CRC and the summary.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/crc.hpp>

namespace acs::ground {

class McapWriter {
 public:
  //! Creates PATH.partial, never over an existing file: PATH and PATH.partial must both be
  //! new (else existed()); close() moves it to PATH. Check ok() and error().
  McapWriter(std::filesystem::path path, const std::string& library);
  //! Closes the file properly if close() was not called.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  bool ok() const { return error_.empty(); }
  //! "cannot write PATH: reason" or "PATH exists: …", empty while all is well.
  const std::string& error() const { return error_; }
  //! The file or its .partial was there already: nothing was written, nothing replaced.
  bool existed() const { return existed_; }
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
  struct Channel {
    std::uint16_t id;
    std::string record;  //!< as written, repeated in the summary
    std::uint32_t sequence = 0;
    std::uint64_t messages = 0;
  };
  void put(std::string_view bytes);
  void record(std::uint8_t opcode, const std::string& content);
  void drain();
  void fail(const std::string& what, int error_number);

  std::filesystem::path path_;
  std::filesystem::path partial_;
  int fd_ = -1;
  std::string buffer_;  //!< written out past kBuffer bytes, and on flush() and close()
  std::string error_;
  bool existed_ = false;
  bool closed_ = false;
  std::uint64_t offset_ = 0;
  boost::crc_32_type data_crc_;
  boost::crc_32_type summary_crc_;
  bool in_summary_ = false;
  std::vector<std::string> schema_records_;  //!< as written, repeated in the summary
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
  std::uint64_t record_at = 0;  //!< the byte its record (or its chunk) begins at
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
  //! At the data end it reads the summary and the footer and checks them.
  std::optional<McapMessage> next();
  //! Set once the data end, the summary, the footer and the closing magic have been read and
  //! checked; a recording cut at a record boundary (a crashed bridge's) ends without.
  bool complete() const { return complete_; }

 private:
  struct Channel {
    std::string topic;
    std::string encoding;
  };
  bool readRecord(std::uint8_t& opcode, std::string& content);
  bool handle(std::uint8_t opcode, const std::string& content, bool in_chunk);
  bool handleChunk(const std::string& content);
  bool dataEnd(const std::string& content);
  bool summaryRecord(std::uint8_t opcode, const std::string& content);
  bool statistics(const std::string& content);
  bool footer(const std::string& content);
  bool fail(const std::string& what);

  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
  std::uint64_t record_start_ = 0;  //!< where the record last read begins
  std::string error_;
  bool done_ = false;
  bool complete_ = false;
  boost::crc_32_type crc_;                  //!< of the section being read, through the last record
  boost::crc_32_type crc_before_;           //!< the same, before the last record
  std::uint64_t summary_start_ = 0;         //!< 0 until the data end has been read
  std::uint64_t summary_offset_start_ = 0;  //!< the first summary offset record, or 0
  std::map<std::uint16_t, std::string> schemas_;  //!< the data section's schema records
  std::map<std::uint16_t, std::string> channel_records_;
  std::map<std::uint16_t, std::uint64_t> counts_;  //!< messages per channel
  std::uint64_t messages_ = 0;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<McapMessage> pending_;  //!< messages of the chunk being read, in file order
  std::size_t next_pending_ = 0;
};

}  // namespace acs::ground
