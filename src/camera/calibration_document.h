#pragma once
// A calibration file's document, read without OpenCV's FileStorage parser (internal to the
// camera module). OpenCV 4.6's YAML and XML parsers crash, throw std::length_error or loop for
// ever on some malformed files, and on some well-formed ones (the calibration fuzzer's, in
// fuzz/regressions/calibration/), so benthic reads OpenCV's formats with robust parsers:
// yaml-cpp for YAML (OpenCV's "%YAML:1.0" header reads as an unknown directive) and JSON, and
// Boost.PropertyTree for XML, into one small tree with OpenCV's meaning of each format.
#include <string>
#include <vector>

namespace benthic {

struct CalibrationNode {
  enum class Kind { kNull, kNumber, kText, kSequence, kMap };
  Kind kind = Kind::kNull;
  double number = 0;     // kNumber (NaN and inf included: YAML's .nan and .inf)
  bool whole = false;    // kNumber written as a whole number ("3", not "3." or "3e0")
  std::string text;      // kText, and kNumber's text
  std::vector<CalibrationNode> items;  // kSequence's items, kMap's values
  std::vector<std::string> keys;       // kMap's keys, in the file's order

  // The member named `key` of a map, or null (the first, if the file gives it twice).
  const CalibrationNode* Member(const std::string& key) const;
};

// The document of `path`: OpenCV's XML when its first character (after a UTF-8 byte order mark
// and white space) is "<" (the root element opencv_storage), else YAML or JSON (OpenCV wants
// "%YAML" first; this takes YAML without it too). BadInput naming the file and where it is
// wrong: a file over 16 MB, control bytes, a syntax error (with the line), more than one
// document, nesting deeper than 32, more than 100 000 values (through YAML's aliases), a top
// level that is not a mapping of keys.
CalibrationNode ReadCalibrationDocument(const std::string& path);

}  // namespace benthic
