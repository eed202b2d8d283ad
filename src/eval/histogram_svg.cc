// histogram.svg: the distribution of the model -> gt distances, bars coloured by the error
// scale, with the mean and the median marked.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "benthic/core/error.h"
#include "benthic/eval/colour_map.h"
#include "benthic/eval/report.h"
#include "benthic/eval/statistics.h"

namespace benthic {
namespace {

constexpr double kWidth = 760, kHeight = 400, kLeft = 70, kRight = 24, kTop = 44, kBottom = 56;
// The bar of errors at or above the clip stands apart, this many bar widths after the last.
constexpr double kGap = 4;

std::string Hex(const Eigen::Vector3f& c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(std::lround(c.x() * 255)),
                static_cast<int>(std::lround(c.y() * 255)),
                static_cast<int>(std::lround(c.z() * 255)));
  return text;
}

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string Short(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// A round step for about `count` ticks up to `top`.
double NiceStep(double top, int count) {
  const double raw = top / count;
  const double power = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10 * power;
}

}  // namespace

namespace {

// The plot's geometry: bars of `bin` metres from 0 to the clip, then the overflow bar apart.
struct Plot {
  double clip = 0;
  int bins = 0;
  double step = 1, y_max = 1;  // y grid step and top, percent
  double width = kWidth - kLeft - kRight, height = kHeight - kTop - kBottom;
  double bar = 1;              // pixels per bar
  double X(double error) const { return kLeft + error / clip * bins * bar; }
  double Y(double percent) const { return kTop + height * (1 - percent / y_max); }
};

void WriteFrame(std::ostringstream& svg, const Plot& p, const std::string& title) {
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\""
      << kHeight << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << kWidth / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
      << Escape(title) << "</text>\n";
  for (double y = 0; y <= p.y_max + 1e-12; y += p.step) {  // horizontal grid and y labels
    svg << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + p.width << "\" y1=\"" << p.Y(y)
        << "\" y2=\"" << p.Y(y) << "\" stroke=\"#dddddd\"/>\n"
        << "<text x=\"" << kLeft - 6 << "\" y=\"" << p.Y(y) + 4 << "\" text-anchor=\"end\">"
        << y << "</text>\n";
  }
  svg << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + p.width << "\" y1=\"" << p.Y(0)
      << "\" y2=\"" << p.Y(0) << "\" stroke=\"black\"/>\n"
      << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft << "\" y1=\"" << kTop << "\" y2=\""
      << p.Y(0) << "\" stroke=\"black\"/>\n"
      << "<text x=\"" << kLeft + p.width / 2 << "\" y=\"" << kHeight - 12
      << "\" text-anchor=\"middle\">distance to the ground truth [m]</text>\n"
      << "<text transform=\"translate(18," << kTop + p.height / 2
      << ") rotate(-90)\" text-anchor=\"middle\">samples [%]</text>\n";
}

void WriteBars(std::ostringstream& svg, const Plot& p, const std::vector<double>& percent) {
  for (int b = 0; b <= p.bins; ++b) {
    const double x = kLeft + (b < p.bins ? b : p.bins + kGap) * p.bar;
    const double error = b < p.bins ? (b + 0.5) * p.clip / p.bins : p.clip;
    svg << "<rect x=\"" << x << "\" y=\"" << p.Y(percent[b]) << "\" width=\"" << p.bar * 0.92
        << "\" height=\"" << p.Y(0) - p.Y(percent[b]) << "\" fill=\""
        << Hex(ErrorColour(error, p.clip)) << "\"/>\n";
  }
}

// x ticks at the legend's stops, and the label of the bar at or above the clip.
void WriteTicks(std::ostringstream& svg, const Plot& p) {
  for (int t = 0; t <= 4; ++t) {
    const double e = p.clip * t / 4;
    svg << "<line x1=\"" << p.X(e) << "\" x2=\"" << p.X(e) << "\" y1=\"" << p.Y(0)
        << "\" y2=\"" << p.Y(0) + 5 << "\" stroke=\"black\"/>\n"
        << "<text x=\"" << p.X(e) << "\" y=\"" << p.Y(0) + 19 << "\" text-anchor=\"middle\">"
        << e << "</text>\n";
  }
  svg << "<text x=\"" << kLeft + (p.bins + kGap + 0.5) * p.bar << "\" y=\"" << p.Y(0) + 19
      << "\" text-anchor=\"middle\">&#8805;" << p.clip << "</text>\n";
}

void WriteMarks(std::ostringstream& svg, const Plot& p, const std::vector<double>& errors) {
  const ErrorStats stats = Summarise(errors);
  const std::pair<const char*, double> marks[] = {{"mean", stats.mean}, {"median", stats.median}};
  for (int k = 0; k < 2; ++k) {
    const double x = p.X(std::min(marks[k].second, p.clip));
    svg << "<line x1=\"" << x << "\" x2=\"" << x << "\" y1=\"" << kTop << "\" y2=\"" << p.Y(0)
        << "\" stroke=\"black\" stroke-dasharray=\"" << (k ? "2,3" : "6,3") << "\"/>\n"
        << "<text x=\"" << kWidth - kRight - 170 << "\" y=\"" << kTop + 14 + 18 * k << "\">"
        << (k ? "&#183;&#183; " : "-- ") << marks[k].first << " " << Short(marks[k].second)
        << " m</text>\n";
  }
  svg << "<text x=\"" << kWidth - kRight - 170 << "\" y=\"" << kTop + 50 << "\">n = "
      << errors.size() << "</text>\n";
}

}  // namespace

std::vector<double> HistogramPercent(const std::vector<double>& errors, double clip, int bins) {
  std::vector<double> percent(bins + 1, 0);  // the last: at or above clip
  for (double e : errors) {
    // In double until it is known to fit: e / clip * bins overflows an int for an error a
    // billion times the clip (a far point, a tiny --clip); NaN goes to the overflow bar.
    const double position = e / clip * bins;
    const int bin = position >= 0 && position < bins ? static_cast<int>(position)
                    : position < 0                   ? 0
                                                     : bins;
    percent[bin] += 1;
  }
  const double total = std::max<double>(1, static_cast<double>(errors.size()));
  for (double& c : percent) c = 100 * c / total;
  return percent;
}

std::string HistogramSvg(const std::vector<double>& errors, double clip, int bins,
                         const std::string& title) {
  const std::vector<double> percent = HistogramPercent(errors, clip, bins);
  Plot plot;
  plot.clip = clip;
  plot.bins = bins;
  const double top = std::max(1e-9, *std::max_element(percent.begin(), percent.end()));
  plot.step = NiceStep(top, 5);
  plot.y_max = std::ceil(top / plot.step) * plot.step;
  plot.bar = plot.width / (bins + kGap + 1);
  std::ostringstream svg;
  WriteFrame(svg, plot, title);
  WriteBars(svg, plot, percent);
  WriteTicks(svg, plot);
  WriteMarks(svg, plot, errors);
  svg << "</svg>\n";
  return svg.str();
}

namespace {

// Line colours for the series, distinct from one another (Okabe and Ito's palette), in turn.
constexpr const char* kSeriesColours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                          "#e69f00", "#56b4e9", "#000000", "#f0e442"};

// Series after the palette's eight are dashed, then dotted, so that no two look alike.
constexpr const char* kSeriesDashes[] = {"", "6,3", "2,2"};

void WriteSeries(std::ostringstream& svg, const Plot& p, const HistogramSeries& s, int index,
                 int count) {
  const std::size_t colours = std::size(kSeriesColours);
  const char* colour = kSeriesColours[index % colours];
  const char* dash = kSeriesDashes[(index / colours) % std::size(kSeriesDashes)];
  const std::string dashes = *dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : "";
  svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\"" << dashes
      << " points=\"";
  for (int b = 0; b < p.bins; ++b) {  // a step per bin, from its left edge to its right
    svg << p.X(b * p.clip / p.bins) << "," << p.Y(s.percent[b]) << " "
        << p.X((b + 1) * p.clip / p.bins) << "," << p.Y(s.percent[b]) << " ";
  }
  svg << "\"/>\n";
  const double x = kLeft + (p.bins + kGap) * p.bar;  // the share at or above the clip
  const double width = p.bar / std::max(1, count);  // side by side, one slot per series
  svg << "<rect x=\"" << x + index * width << "\" y=\""
      << p.Y(s.percent[p.bins]) << "\" width=\"" << width << "\" height=\""
      << p.Y(0) - p.Y(s.percent[p.bins]) << "\" fill=\"" << colour << "\"/>\n";
  svg << "<line x1=\"" << kWidth - kRight - 230 << "\" x2=\"" << kWidth - kRight - 208
      << "\" y1=\"" << kTop + 10 + 18 * index << "\" y2=\"" << kTop + 10 + 18 * index
      << "\" stroke=\"" << colour << "\" stroke-width=\"3\"" << dashes << "/>\n<text x=\""
      << kWidth - kRight - 202 << "\" y=\"" << kTop + 14 + 18 * index << "\">" << Escape(s.label)
      << "</text>\n";
}

}  // namespace

std::string HistogramsSvg(const std::vector<HistogramSeries>& series, double clip,
                          const std::string& title) {
  if (series.empty()) throw BadInput("a histogram plot needs at least one series");
  Plot plot;
  plot.clip = clip;
  plot.bins = static_cast<int>(series.front().percent.size()) - 1;
  double top = 1e-9;
  for (const HistogramSeries& s : series) {
    if (static_cast<int>(s.percent.size()) != plot.bins + 1 || plot.bins < 1) {
      throw BadInput(s.label + ": its histogram has " + std::to_string(s.percent.size()) +
                     " bins, the first series " + std::to_string(plot.bins + 1) +
                     ": they cannot share a plot");
    }
    top = std::max(top, *std::max_element(s.percent.begin(), s.percent.end()));
  }
  plot.step = NiceStep(top, 5);
  plot.y_max = std::ceil(top / plot.step) * plot.step;
  plot.bar = plot.width / (plot.bins + kGap + 1);
  std::ostringstream svg;
  WriteFrame(svg, plot, title);
  WriteTicks(svg, plot);
  for (std::size_t i = 0; i < series.size(); ++i) {
    WriteSeries(svg, plot, series[i], static_cast<int>(i), static_cast<int>(series.size()));
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace benthic
