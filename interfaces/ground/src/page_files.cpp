#include "acs/ground/page_files.hpp"

#include <fstream>
#include <sstream>
#include <utility>

namespace acs::ground {

namespace {

const char* mimeOf(const std::filesystem::path& p) {
  static const std::pair<const char*, const char*> types[] = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".woff", "font/woff"}};
  const std::string ext = p.extension().string();
  for (const auto& [extension, type] : types) {
    if (ext == extension) {
      return type;
    }
  }
  return nullptr;
}

std::optional<std::string> readFile(const std::filesystem::path& p) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    return std::nullopt;
  }
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return in ? std::optional<std::string>(s.str()) : std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> pageFile(std::string_view target,
                                              const std::filesystem::path& root) {
  target = target.substr(0, target.find('?'));
  if (target.empty() || target[0] != '/') {
    return std::nullopt;
  }
  std::string rel(target.substr(1));
  if (rel.empty() || rel.back() == '/') {
    rel += "index.html";  // a folder names its index
  }
  for (const char c : rel) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '-' || c == '/';
    if (!plain) {
      return std::nullopt;
    }
  }
  // A leading '/' would make the name absolute, and root / name the name alone.
  if (rel.find("//") != std::string::npos || rel[0] == '.' || rel[0] == '/' ||
      rel.find("/.") != std::string::npos) {
    return std::nullopt;
  }
  return root / rel;
}

std::optional<PageFile> readPageFile(std::string_view target, const std::filesystem::path& root) {
  const auto file = pageFile(target, root);
  const char* type = file ? mimeOf(*file) : nullptr;
  auto body = type != nullptr ? readFile(*file) : std::nullopt;
  if (!body) {
    return std::nullopt;
  }
  const bool openmct = target.rfind("/openmct/", 0) == 0;
  return PageFile{std::move(*body), type, openmct ? kOpenMctPolicy : kPagePolicy};
}

}  // namespace acs::ground
