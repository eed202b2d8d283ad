// The magic + version first line of benthic's file formats (format_header.h).
#include "benthic/core/format_header.h"

#include <charconv>

#include "benthic/core/error.h"

namespace benthic {

std::string FormatLine(const FileFormat& format) {
  return std::string(format.magic) + " " + std::to_string(format.version);
}

int CheckFormatLine(std::string_view line, const FileFormat& format, const std::string& path) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const std::string expected = FormatLine(format);
  const std::string got(line);
  const std::string magic = std::string(format.magic) + " ";
  if (line.substr(0, magic.size()) != magic) {
    throw BadInput(path + ": not a " + std::string(format.what) + ": its first line is '" + got +
                   "', expected '" + expected + "'");
  }
  const std::string_view number = line.substr(magic.size());
  int version = 0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), version);
  if (error != std::errc() || end != number.data() + number.size() || version < 1) {
    throw BadInput(path + " line 1: expected '" + expected + "', got '" + got + "'");
  }
  if (version > format.version) {
    throw BadInput(path + ": written by a newer benthic (" + std::string(format.noun) +
                   " version " + std::to_string(version) + "; this benthic reads version " +
                   std::to_string(format.version) + " and older): update benthic");
  }
  return version;
}

}  // namespace benthic
