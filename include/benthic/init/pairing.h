#pragma once
// Pairing left and right images by a key in their file names. The key is group 1 of a regular
// expression searched in the file name (default: the last number, so left07.jpg pairs with
// right07.jpg and cam0/000123.png with cam1/000123.png). Numeric keys compare as numbers
// ("7" == "007"); frames are ordered by key.
#include <string>
#include <vector>

namespace benthic {

struct ImagePair {
  std::string key;
  std::string left;
  std::string right;
};

struct Pairing {
  std::vector<ImagePair> pairs;       // ordered by key
  std::vector<std::string> unpaired;  // images with no partner (or no key), sorted
};

// Throws BadInput for an invalid regex, one without a capture group, or two images of one side
// with the same key.
Pairing PairImages(const std::vector<std::string>& left, const std::vector<std::string>& right,
                   const std::string& pair_regex);

// The key of one file name; empty when the regex does not match.
std::string PairKey(const std::string& path, const std::string& pair_regex);

}  // namespace benthic
