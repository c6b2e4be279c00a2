#include "output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace fs = std::filesystem;

namespace acs::tools {

namespace {
std::string errnoText() { return errno != 0 ? std::strerror(errno) : "unknown error"; }
}  // namespace

OutputFile::OutputFile(fs::path path)
    : path_(std::move(path)),
      temp_(path_.parent_path() /
            ("." + path_.filename().string() + ".partial-" + std::to_string(getpid()))) {
  std::error_code ec;
  if (fs::is_directory(path_, ec)) {
    error_ = "cannot write " + path_.string() + ": it is a folder";
    return;
  }
  errno = 0;
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    fail(errnoText());
  }
}

OutputFile::~OutputFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void OutputFile::fail(const std::string& reason) {
  if (error_.empty()) {
    error_ = "cannot write " + path_.string() + ": " + reason;
  }
}

bool OutputFile::commit() {
  if (!ok()) {
    return false;
  }
  errno = 0;
  out_.flush();
  if (!out_) {
    fail(errnoText());
    return false;
  }
  out_.close();
  if (out_.fail()) {
    fail(errnoText());
    return false;
  }
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) {
    fail(ec.message());
    return false;
  }
  committed_ = true;
  return true;
}

std::string makeOutputDir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    return "cannot create " + dir.string() + ": " + ec.message();
  }
  if (!fs::is_directory(dir, ec)) {
    return "cannot create " + dir.string() + ": a file of that name exists";
  }
  return {};
}

}  // namespace acs::tools
