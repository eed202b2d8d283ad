#pragma once
// Packing rectangles (the charts, padding included) into as few square-ish textures of at most
// `max_size` texels a side as a shelf packer finds: the rectangles, tallest first, are laid
// left to right on shelves, a new shelf above when a row is full and a new texture when the
// shelves reach `max_size`. A texture's width is the smallest power of two that holds the
// widest rectangle and about the square root of all their area (at most `max_size`); its
// height is what its shelves use, rounded up to a multiple of 4.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace benthic {

struct PlacedRect {
  int atlas = 0;
  Eigen::Vector2i origin{0, 0};  // texels, the top-left corner (rows top to bottom)
};

struct Packing {
  std::vector<PlacedRect> rects;           // in the order given
  std::vector<Eigen::Vector2i> atlases;    // width, height of each texture
};

// BadInput naming `option` (e.g. "--max-texture-size 512") when a rectangle is larger than
// `max_size` either way.
Packing PackRectangles(const std::vector<Eigen::Vector2i>& sizes, int max_size,
                       const std::string& option);

}  // namespace benthic
