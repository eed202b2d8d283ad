#include "calibration_document.h"

#include <algorithm>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "benthic/core/error.h"

namespace benthic {
namespace {

// The largest calibration file read: OpenCV's are a few kilobytes.
constexpr std::uintmax_t kMaxBytes = 16u << 20;
// The deepest nesting read (OpenCV's files: a matrix in the top level, its data in it).
constexpr int kMaxDepth = 32;
// The most values read (OpenCV's files: a few dozen).
constexpr long long kMaxValues = 100000;

using Kind = CalibrationNode::Kind;

// A plain scalar's number, as OpenCV's parsers read one: decimal, with YAML's .nan and .inf;
// "nan", "0x10" or "1,5" are text.
bool ParseNumber(const std::string& s, double* value, bool* whole) {
  const std::size_t sign = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  const std::string unsigned_part = s.substr(sign);
  // YAML's and OpenCV's .nan and .inf, in any case (OpenCV writes .Nan and .Inf), signed.
  std::string lower = unsigned_part;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".nan" || lower == ".inf") {
    *value = lower == ".nan" ? std::numeric_limits<double>::quiet_NaN()
                             : std::numeric_limits<double>::infinity();
    if (s[0] == '-') *value = -*value;
    *whole = false;
    return true;
  }
  if (unsigned_part.empty() ||
      unsigned_part.find_first_not_of("0123456789.eE+-") != std::string::npos ||
      unsigned_part.find_first_of("0123456789") == std::string::npos) {
    return false;
  }
  char* end = nullptr;
  *value = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return false;
  *whole = unsigned_part.find_first_not_of("0123456789") == std::string::npos;
  return true;
}

CalibrationNode Scalar(const std::string& text, bool quoted) {
  CalibrationNode node;
  node.text = text;
  node.kind = !quoted && ParseNumber(text, &node.number, &node.whole) ? Kind::kNumber : Kind::kText;
  return node;
}

void CheckDepth(const std::string& path, int depth) {
  if (depth > kMaxDepth) {
    throw BadInput(path + ": nested more than " + std::to_string(kMaxDepth) +
                   " levels deep: not a calibration file");
  }
}

// yaml-cpp's parser events, ignored: only how many documents the text holds is asked.
class IgnoreEvents : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// YAML's aliases repeat a node without repeating its text, so a few lines can stand for
// billions of values: the values read are counted.
void CountValue(const std::string& path, long long* values) {
  if (++*values > kMaxValues) {
    throw BadInput(path + ": holds more than " + std::to_string(kMaxValues) +
                   " values (YAML aliases repeat them): not a calibration file");
  }
}

CalibrationNode FromYaml(const std::string& path, const YAML::Node& yaml, int depth,
                         long long* values) {
  CheckDepth(path, depth);
  CountValue(path, values);
  CalibrationNode node;
  switch (yaml.Type()) {
    case YAML::NodeType::Scalar:
      // yaml-cpp tags a quoted scalar "!": text, as in OpenCV ("700" in quotes is a string).
      return Scalar(yaml.Scalar(), yaml.Tag() == "!");
    case YAML::NodeType::Sequence:
      node.kind = Kind::kSequence;
      for (const YAML::Node& item : yaml) {
        node.items.push_back(FromYaml(path, item, depth + 1, values));
      }
      return node;
    case YAML::NodeType::Map:
      // The tag (OpenCV's !!opencv-matrix) is not needed: a matrix is known by its members.
      node.kind = Kind::kMap;
      for (const auto& member : yaml) {
        if (!member.first.IsScalar()) {
          throw BadInput(path + ": line " + std::to_string(member.first.Mark().line + 1) +
                         ": a key that is not a name");
        }
        if (node.Member(member.first.Scalar()) != nullptr) {
          throw BadInput(path + ": line " + std::to_string(member.first.Mark().line + 1) +
                         ": key '" + member.first.Scalar() +
                         "' is given twice; give each value once");
        }
        node.keys.push_back(member.first.Scalar());
        node.items.push_back(FromYaml(path, member.second, depth + 1, values));
      }
      return node;
    default:
      return node;  // null
  }
}

CalibrationNode ReadYaml(const std::string& path, const std::string& text) {
  try {
    // Documents are counted with the event parser, at most two: yaml-cpp 0.7's LoadAll loops
    // for ever on some text (",?x v=\"5"), an endless run of empty documents.
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    IgnoreEvents ignore;
    int documents = 0;
    while (documents < 2 && parser.HandleNextDocument(ignore)) ++documents;
    if (documents > 1) {
      throw BadInput(path + ": holds more than one YAML document; a calibration file holds one");
    }
    long long values = 0;
    return FromYaml(path, YAML::Load(text), 0, &values);
  } catch (const YAML::Exception& e) {
    const std::string where =
        e.mark.is_null() ? "" : ": line " + std::to_string(e.mark.line + 1) + ", column " +
                                    std::to_string(e.mark.column + 1);
    throw BadInput(path + where + ": not well-formed YAML (" + e.msg + ")");
  }
}

std::string Trim(const std::string& s) {
  const std::size_t first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

// An element of OpenCV's XML: child elements named "_" are a sequence's items, other children
// a map's members; text is one value, or several separated by white space (a sequence), or a
// quoted string. Attributes (OpenCV's type_id="opencv-matrix") are not needed.
CalibrationNode FromXml(const std::string& path, const boost::property_tree::ptree& element,
                        int depth) {
  CheckDepth(path, depth);
  CalibrationNode node;
  bool all_items = true;
  bool any_child = false;
  for (const auto& [name, child] : element) {
    if (name == "<xmlattr>") continue;
    any_child = true;
    all_items = all_items && name == "_";
  }
  if (any_child) {
    node.kind = all_items ? Kind::kSequence : Kind::kMap;
    for (const auto& [name, child] : element) {
      if (name == "<xmlattr>") continue;
      if (!all_items && node.Member(name) != nullptr) {
        throw BadInput(path + ": element <" + name + "> is given twice; give each value once");
      }
      if (!all_items) node.keys.push_back(name);
      node.items.push_back(FromXml(path, child, depth + 1));
    }
    return node;
  }
  const std::string text = Trim(element.data());
  if (text.empty()) return node;  // null
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
    return Scalar(text.substr(1, text.size() - 2), true);
  }
  std::istringstream words(text);
  std::vector<std::string> values{std::istream_iterator<std::string>(words),
                                  std::istream_iterator<std::string>()};
  if (values.size() == 1) return Scalar(values[0], false);
  node.kind = Kind::kSequence;
  for (const std::string& value : values) node.items.push_back(Scalar(value, false));
  return node;
}

CalibrationNode ReadXml(const std::string& path, const std::string& text) {
  // PropertyTree's parser recurses per element: bound the nesting first, skipping what its
  // parser skips as it does (a comment to "-->", CDATA to "]]>", a declaration to "?>",
  // ignoring quotes), so that nothing hides an element from the count. In an element's tag,
  // quotes are attribute values and may hold ">"; "</" closes an element, "/>" ends an empty one.
  // A DOCTYPE (entities, which OpenCV never writes) is refused.
  int depth = 0;
  const auto skip_to = [&](std::size_t from, const char* end_mark) {
    const std::size_t end = text.find(end_mark, from);
    return end == std::string::npos ? text.size() : end + std::char_traits<char>::length(end_mark);
  };
  for (std::size_t i = text.find('<'); i < text.size(); i = text.find('<', i)) {
    if (text.compare(i, 4, "<!--") == 0) {
      i = skip_to(i + 4, "-->");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      i = skip_to(i + 9, "]]>");
    } else if (text.compare(i, 2, "<?") == 0) {
      i = skip_to(i + 2, "?>");
    } else if (text.compare(i, 2, "<!") == 0) {
      throw BadInput(path + ": an XML DOCTYPE or other <! declaration is not OpenCV's XML");
    } else {
      const bool closing = text.compare(i, 2, "</") == 0;
      char quote = 0;
      std::size_t end = i + 1;
      for (; end < text.size(); ++end) {
        const char c = text[end];
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (!closing && (c == '"' || c == '\'')) {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      if (end >= text.size()) break;  // a tag without its end: the parser says where
      if (closing) {
        depth = std::max(0, depth - 1);
      } else if (text[end - 1] != '/') {
        CheckDepth(path, ++depth);
      }
      i = end + 1;
    }
  }
  boost::property_tree::ptree tree;
  try {
    std::istringstream stream(text);
    boost::property_tree::read_xml(stream, tree, boost::property_tree::xml_parser::no_comments);
  } catch (const boost::property_tree::xml_parser_error& e) {
    throw BadInput(path + ": line " + std::to_string(e.line()) + ": not well-formed XML (" +
                   e.message() + ")");
  }
  const auto storage = tree.get_child_optional("opencv_storage");
  if (!storage || tree.size() != 1) {
    throw BadInput(path + ": not OpenCV's XML: its root element is not <opencv_storage>");
  }
  return FromXml(path, *storage, 0);
}

}  // namespace

const CalibrationNode* CalibrationNode::Member(const std::string& key) const {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == key) return &items[i];
  }
  return nullptr;
}

CalibrationNode ReadCalibrationDocument(const std::string& path) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (!error && bytes > kMaxBytes) {
    throw BadInput(path + ": " + std::to_string(bytes >> 20) + " MB is not a calibration file "
                   "(OpenCV's YAML, JSON or XML text, a few kilobytes)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open()) {
    throw BadInput(path + ": cannot open the calibration file (" + std::strerror(errno) + ")");
  }
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw BadInput(path + ": cannot read the calibration file");
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", c);
      throw BadInput(path + ": byte " + std::to_string(i) + " is " + code + ", a control "
                     "character: a calibration file is YAML, JSON or XML text (is this the "
                     "right file?)");
    }
  }
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const CalibrationNode root = first != std::string::npos && text[first] == '<'
                                   ? ReadXml(path, text)
                                   : ReadYaml(path, text);
  if (root.kind != Kind::kMap) {
    throw BadInput(path + ": not an OpenCV calibration file: its top level is not a mapping of "
                   "keys (K1, D1, ..., image_width)");
  }
  return root;
}

}  // namespace benthic
