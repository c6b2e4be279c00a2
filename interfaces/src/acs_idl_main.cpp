// acs-idl FILE: writes the bus's IDL (acs::bus::idlText, expanded from the declaration of the
// messages) to FILE for fastddsgen, at build time. FILE is left untouched when it already
// holds that text, so that the bindings are regenerated only when a field changes.
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>

#include "acs/bus/message_text.hpp"
#include "exit_codes.hpp"

namespace exit_code = acs::tools::exit_code;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: acs-idl FILE (writes the bus's IDL to FILE)\n";
    return exit_code::kUsage;
  }
  // NOLINTNEXTLINE(cppcoreguidelines-pro-bounds-pointer-arithmetic): main's argv, counted above
  const std::string path = argv[1];
  const std::string idl = acs::bus::idlText();
  std::ifstream in(path, std::ios::binary);
  const std::string old{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.is_open() && old == idl) {
    return exit_code::kOk;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << idl;
  out.close();
  if (!out) {
    std::cerr << "acs-idl: cannot write '" << path << "'\n";
    return exit_code::kFailure;
  }
  return exit_code::kOk;
}
