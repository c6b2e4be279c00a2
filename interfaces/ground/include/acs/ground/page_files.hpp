// The console page's static files (interfaces/ICD.md, "Ground console: HTTP"): what a GET may
// name inside the page folder, and the media type each file is served as.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace acs::ground {

//! The Content-Security-Policy of every answer: the page loads only its own files and talks
//! only to its own origin; nobody may frame it.
constexpr const char* kPagePolicy =
    "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; "
    "connect-src 'self'; frame-ancestors 'none'";
//! The same for the Open MCT view's files (under openmct/), and two more sources: Open MCT
//! compiles its views' templates at run time (eval) and inlines its symbol fonts (data:).
constexpr const char* kOpenMctPolicy =
    "default-src 'self'; script-src 'self' 'unsafe-eval'; font-src 'self' data:; "
    "style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; connect-src 'self'; "
    "frame-ancestors 'none'";

struct PageFile {
  std::string body;
  const char* type;    //!< its Content-Type ("text/html; charset=utf-8", …)
  const char* policy;  //!< its Content-Security-Policy (kPagePolicy or kOpenMctPolicy)
};

//! The file a GET's target names inside root (a folder, "/" or "/openmct/", names its
//! index.html; a query is ignored), or nullopt: only plain names (letters, digits, . _ - /),
//! no "..", no hidden files, no empty parts.
std::optional<std::filesystem::path> pageFile(std::string_view target,
                                              const std::filesystem::path& root);

//! The file served for the target, or nullopt (then 404): absent, not a regular file, not of
//! a served type (.html, .js, .css, .json, .svg, .png, .woff), or unreadable. A file under
//! openmct/ has kOpenMctPolicy, every other kPagePolicy.
std::optional<PageFile> readPageFile(std::string_view target, const std::filesystem::path& root);

}  // namespace acs::ground
