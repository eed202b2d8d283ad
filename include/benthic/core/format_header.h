#pragma once
// The first line of every benthic-owned file format: a magic word and a version number,
// "benthic-rig 1". Writers put FormatLine() first; readers check it with CheckFormatLine(),
// which refuses another magic and a newer version with a message naming the file, and returns
// the version so that an older one can be migrated by one code path.
#include <string>
#include <string_view>

namespace benthic {

struct FileFormat {
  std::string_view magic;  // what comes before the version: "benthic-rig", "# benthic-synth poses"
  int version = 1;         // the newest version this benthic writes and reads
  std::string_view what;   // for messages: "not a <what>" ("benthic rig file")
  std::string_view noun;   // for messages: "(<noun> version 2; ...)" ("rig file")
};

// "<magic> <version>" without a newline.
std::string FormatLine(const FileFormat& format);

// Checks `line` (the file's first line, without its newline) and returns its version, 1 to
// format.version. BadInput naming `path` when the magic is not there ("not a <what>"), the
// version is not a positive integer followed by nothing, or it is newer than format.version
// ("written by a newer benthic (<noun> version N; this benthic reads version M and older):
// update benthic").
int CheckFormatLine(std::string_view line, const FileFormat& format, const std::string& path);

}  // namespace benthic
