// The console page's static files (interfaces/ICD.md, "Ground console: HTTP"): what a GET may
// name inside the page folder, and the media type each file is served as.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace acs::ground {

struct PageFile {
  std::string body;
  const char* type;  //!< its Content-Type ("text/html; charset=utf-8", …)
};

//! The file a GET's target names inside root (a folder, "/" or "/openmct/", names its
//! index.html; a query is ignored), or nullopt: only plain names (letters, digits, . _ - /),
//! no "..", no hidden files, no empty parts.
std::optional<std::filesystem::path> pageFile(std::string_view target,
                                              const std::filesystem::path& root);

//! The file served for the target, or nullopt (then 404): absent, not a regular file, not of
//! a served type (.html, .js, .css, .json, .svg, .png, .woff), or unreadable.
std::optional<PageFile> readPageFile(std::string_view target, const std::filesystem::path& root);

}  // namespace acs::ground
