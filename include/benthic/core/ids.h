#pragma once
// Typed ids: an ImageId cannot be passed where a CameraId is expected.
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

namespace benthic {

template <typename Tag>
struct Id {
  std::int64_t value = -1;  // -1: not assigned yet

  constexpr Id() = default;
  constexpr explicit Id(std::int64_t v) : value(v) {}
  constexpr bool Valid() const { return value >= 0; }
  friend constexpr bool operator==(Id a, Id b) { return a.value == b.value; }
  friend constexpr bool operator!=(Id a, Id b) { return a.value != b.value; }
  friend constexpr bool operator<(Id a, Id b) { return a.value < b.value; }
  friend std::ostream& operator<<(std::ostream& os, Id id) { return os << id.value; }
};

// An id as its number, for messages: "image " + IdText(id).
template <typename Tag>
std::string IdText(Id<Tag> id) {
  return std::to_string(id.value);
}

using CameraId = Id<struct CameraIdTag>;
using ImageId = Id<struct ImageIdTag>;
using FrameId = Id<struct FrameIdTag>;
using RigId = Id<struct RigIdTag>;
using Point3DId = Id<struct Point3DIdTag>;
using StageRunId = Id<struct StageRunIdTag>;

}  // namespace benthic

template <typename Tag>
struct std::hash<benthic::Id<Tag>> {
  std::size_t operator()(benthic::Id<Tag> id) const { return std::hash<std::int64_t>()(id.value); }
};
