#include "output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

namespace fs = std::filesystem;

namespace acs::tools {

FdStreamBuf::FdStreamBuf() { setp(buffer_.data(), buffer_.data() + buffer_.size()); }

bool FdStreamBuf::drain() {
  const char* p = pbase();
  while (error_ == 0 && p < pptr()) {
    const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
    if (n < 0 && errno != EINTR) {
      error_ = errno;
    } else if (n > 0) {
      p += n;
    }
  }
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return error_ == 0;
}

FdStreamBuf::int_type FdStreamBuf::overflow(int_type c) {
  if (!drain()) {
    return traits_type::eof();
  }
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

int FdStreamBuf::sync() { return drain() ? 0 : -1; }

namespace {

// How PATH's temporary names start (the writing process's id follows).
std::string partialPrefix(const fs::path& path) {
  return "." + path.filename().string() + ".partial-";
}

// Removes the temporary siblings of PATH that processes no longer alive left (a SIGKILL
// skips every clean-up): a folder written into again does not gather them.
void removeOrphans(const fs::path& path) {
  const std::string prefix = partialPrefix(path);
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(
           path.parent_path().empty() ? fs::path(".") : path.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    const std::string pid = name.substr(std::min(name.size(), prefix.size()));
    if (name.rfind(prefix, 0) != 0 || pid.empty() || pid.size() > 9 ||
        pid.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) {
      fs::remove(e.path(), ec);
    }
  }
}

}  // namespace

OutputFile::OutputFile(fs::path path)
    : path_(std::move(path)),
      temp_(path_.parent_path() / (partialPrefix(path_) + std::to_string(getpid()))),
      out_(&buffer_) {
  std::error_code ec;
  if (fs::is_directory(path_, ec)) {
    error_ = "cannot write " + path_.string() + ": it is a folder";
    return;
  }
  removeOrphans(path_);
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    fail(errno);
    return;
  }
  buffer_.attach(fd_);
}

OutputFile::~OutputFile() {
  if (!committed_) {
    close();
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void OutputFile::fail(int error_number) {
  if (error_.empty()) {
    error_ = "cannot write " + path_.string() + ": " + std::strerror(error_number);
  }
}

void OutputFile::close() {
  if (fd_ >= 0 && ::close(fd_) != 0 && ok()) {
    fail(errno);
  }
  fd_ = -1;
}

bool OutputFile::commit() {
  if (!ok()) {
    return false;
  }
  out_.flush();
  if (buffer_.error() != 0 || !out_) {
    fail(buffer_.error() != 0 ? buffer_.error() : EIO);
    return false;
  }
  close();
  std::error_code ec;
  if (ok()) {
    fs::rename(temp_, path_, ec);
  }
  if (ec) {
    error_ = "cannot write " + path_.string() + ": " + ec.message();
  }
  committed_ = ok();
  return committed_;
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
