// Output that is never presented half-written: every file a tool writes goes to a temporary
// name beside its final one and is renamed into place only when complete; a run that fails or
// is interrupted leaves nothing under the final name, and the temporary file of a process that
// was killed is removed by the next write of that name. Errors name the path and the reason.
#pragma once

#include <array>
#include <filesystem>
#include <ostream>
#include <streambuf>
#include <string>

namespace acs::tools {

//! A stream buffer on a file descriptor that keeps the errno of the first failed write, so a
//! full disk is reported as such, not as "cannot write".
class FdStreamBuf : public std::streambuf {
 public:
  FdStreamBuf();
  void attach(int fd) { fd_ = fd; }
  int error() const { return error_; }  //!< errno of the first failure, 0 if none

 protected:
  int_type overflow(int_type c) override;
  int sync() override;

 private:
  bool drain();

  int fd_ = -1;
  int error_ = 0;
  std::array<char, 1 << 16> buffer_{};
};

class OutputFile {
 public:
  //! Opens PATH's temporary sibling; check ok() and error().
  explicit OutputFile(std::filesystem::path path);
  //! Removes the temporary file unless commit() succeeded.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  bool ok() const { return error_.empty(); }
  //! "cannot write PATH: reason", empty while all is well.
  const std::string& error() const { return error_; }
  std::ostream& stream() { return out_; }
  const std::filesystem::path& path() const { return path_; }

  //! Flushes, closes and renames the file into place; false (and error()) on any failure.
  bool commit();

 private:
  void fail(int error_number);
  void close();

  std::filesystem::path path_;
  std::filesystem::path temp_;
  int fd_ = -1;
  FdStreamBuf buffer_;
  std::ostream out_;
  std::string error_;
  bool committed_ = false;
};

//! Writes PATH whole through an OutputFile, the content from write(stream); "" or why not.
template <class Write>
std::string writeFile(const std::filesystem::path& path, Write write) {
  OutputFile file(path);
  if (file.ok()) {
    write(file.stream());
  }
  return file.commit() ? std::string() : file.error();
}

//! Creates DIR and its parents; returns "" or "cannot create DIR: reason".
std::string makeOutputDir(const std::filesystem::path& dir);

}  // namespace acs::tools
