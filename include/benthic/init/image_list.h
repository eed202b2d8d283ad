#pragma once
// Listing a survey's images from what the user typed: a folder (its files with an image
// extension, see image/image_probe.h) or a glob in the last path component ('shots/left*.jpg';
// every match is taken, and later probed). Not recursive.
#include <string>
#include <vector>

namespace benthic {

// Absolute, lexically normal paths sorted by file name. Throws BadInput naming `spec` when the
// folder does not exist or nothing matches. `option` ("--left") is used in messages.
std::vector<std::string> ListImages(const std::string& spec, const std::string& option);

// The deepest folder containing every path (the project's image root), and each path relative
// to it with '/' separators.
std::string CommonRoot(const std::vector<std::string>& paths);
std::string RelativeName(const std::string& path, const std::string& root);

}  // namespace benthic
