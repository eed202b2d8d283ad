// The camera trajectory seen from above: placing the unregistered frames, and the SVG
// (report/plots.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "benthic/report/plots.h"
#include "benthic/report/html.h"

namespace benthic {
namespace {
using namespace report_detail;

constexpr double kMargin = 24;

// The largest 1, 2 or 5 times a power of ten at most `length`.
double RoundLengthBelow(double length) {
  const double power = std::pow(10, std::floor(std::log10(length)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * power <= length * (1 + 1e-12)) return m * power;
  }
  return power;
}

std::string Circle(const Eigen::Vector2d& p, double r, const std::string& style) {
  return "<circle cx=\"" + Num(p.x()) + "\" cy=\"" + Num(p.y()) + "\" r=\"" + Num(r) + "\" " +
         style;
}

std::string Cross(const Eigen::Vector2d& p, const std::string& name) {
  const double d = 5;
  std::string svg = "<g class=\"unregistered\" stroke=\"#d62728\" stroke-width=\"2\"><title>" +
                    Escape(name) + " (unregistered)</title>";
  svg += "<line x1=\"" + Num(p.x() - d) + "\" y1=\"" + Num(p.y() - d) + "\" x2=\"" +
         Num(p.x() + d) + "\" y2=\"" + Num(p.y() + d) + "\"/>";
  svg += "<line x1=\"" + Num(p.x() - d) + "\" y1=\"" + Num(p.y() + d) + "\" x2=\"" +
         Num(p.x() + d) + "\" y2=\"" + Num(p.y() - d) + "\"/></g>\n";
  return svg;
}

// Across the bottom margin: a round length of at most a quarter of the picture's longer side.
std::string ScaleBar(const ScreenFit& fit, int long_side, const std::string& unit) {
  const double room = std::max(1.0, (long_side - 2 * kMargin) / 4);
  const double length = RoundLengthBelow(room / fit.scale);
  const double pixels = length * fit.scale;
  const double y = fit.height - 8.0, x = kMargin;
  return "<g class=\"scale\"><line x1=\"" + Num(x) + "\" y1=\"" + Num(y) + "\" x2=\"" +
         Num(x + pixels) + "\" y2=\"" + Num(y) + "\" stroke=\"black\" stroke-width=\"2\"/>"
         "<text x=\"" + Num(x + pixels + 6) + "\" y=\"" + Num(y + 4) + "\">" + Num(length) + " " +
         Escape(unit) + "</text></g>\n";
}

}  // namespace

std::vector<PlacedFrame> PlaceFrames(const std::vector<SurveyFrame>& frames) {
  std::vector<std::size_t> registered;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].centre) registered.push_back(i);
  }
  if (registered.empty()) return {};
  std::vector<PlacedFrame> placed;
  std::size_t next = 0;  // the first registered frame at or after i
  for (std::size_t i = 0; i < frames.size(); ++i) {
    while (next < registered.size() && registered[next] < i) ++next;
    PlacedFrame p{frames[i].name, {}, frames[i].centre.has_value()};
    if (p.registered) {
      p.position = *frames[i].centre;
    } else if (next == 0 || next == registered.size()) {  // before the first, after the last
      p.position = *frames[registered[next == 0 ? 0 : registered.size() - 1]].centre;
    } else {
      const std::size_t a = registered[next - 1], b = registered[next];
      const double t = static_cast<double>(i - a) / static_cast<double>(b - a);
      p.position = *frames[a].centre + t * (*frames[b].centre - *frames[a].centre);
    }
    placed.push_back(std::move(p));
  }
  return placed;
}

std::string TrajectorySvg(const std::vector<PlacedFrame>& frames, const TopView& view,
                          int long_side, const std::string& unit) {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d max = -min;
  for (const PlacedFrame& f : frames) {
    min = min.cwiseMin(view.Screen(f.position));
    max = max.cwiseMax(view.Screen(f.position));
  }
  if (frames.empty()) min = max = Eigen::Vector2d::Zero();
  const ScreenFit fit = FitScreen(min, max, long_side, kMargin);
  // Wide enough for the scale bar and its label, whatever the path's shape.
  const int width = std::max(fit.width, static_cast<int>(kMargin) + long_side / 4 + 100);
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" +
                    Num(width) + "\" height=\"" + Num(fit.height) + "\" viewBox=\"0 0 " +
                    Num(width) + " " + Num(fit.height) +
                    "\" font-family=\"sans-serif\" font-size=\"12\">\n"
                    "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::string path;
  for (const PlacedFrame& f : frames) {
    const Eigen::Vector2d p = fit.Pixel(view.Screen(f.position));
    if (!path.empty()) path += ' ';
    path += Num(p.x()) + "," + Num(p.y());
  }
  svg += "<polyline points=\"" + path + "\" fill=\"none\" stroke=\"#999999\"/>\n";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Eigen::Vector2d p = fit.Pixel(view.Screen(frames[i].position));
    if (i == 0) svg += Circle(p, 8, "fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"2\"/>\n");
    if (frames[i].registered) {
      svg += Circle(p, 4, "class=\"registered\" fill=\"#1f77b4\"><title>" +
                              Escape(frames[i].name) + "</title></circle>\n");
    } else {
      svg += Cross(p, frames[i].name);
    }
  }
  if (!frames.empty()) svg += ScaleBar(fit, long_side, unit);
  return svg + "</svg>\n";
}

}  // namespace benthic
