// The histogram of the reprojection errors: the bins and the SVG (report/plots.h).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "benthic/report/plots.h"
#include "benthic/report/html.h"

namespace benthic {
namespace {
using namespace report_detail;

constexpr double kWidth = 640, kHeight = 320, kLeft = 60, kRight = 20, kTop = 20, kBottom = 50;
constexpr std::size_t kGap = 3;  // bar widths between the last bin and the overflow bar

// Linear interpolation between order statistics of sorted values (h = q (n - 1)).
double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double h = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

std::string Rect(double x, double y, double w, double h, const std::string& fill) {
  return "<rect x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" width=\"" + Num(w) + "\" height=\"" +
         Num(h) + "\" fill=\"" + fill + "\"/>\n";
}

std::string Text(double x, double y, const std::string& anchor, const std::string& text) {
  return "<text x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" text-anchor=\"" + anchor + "\">" +
         text + "</text>\n";
}

std::string VerticalLine(double x, double y1, double y2, const std::string& style) {
  return "<line x1=\"" + Num(x) + "\" x2=\"" + Num(x) + "\" y1=\"" + Num(y1) + "\" y2=\"" +
         Num(y2) + "\" " + style + "/>\n";
}

}  // namespace

Histogram BinValues(const std::vector<double>& values, int bins, double upper) {
  Histogram h;
  h.upper = upper;
  h.counts.assign(static_cast<std::size_t>(std::max(1, bins)), 0);
  std::vector<double> kept;
  for (const double v : values) {
    if (!(v >= 0)) continue;  // NaN or negative: not an error
    kept.push_back(v);
    if (v >= upper) {
      ++h.overflow;
    } else {
      const auto b = static_cast<std::size_t>(v / upper * static_cast<double>(h.counts.size()));
      ++h.counts[std::min(b, h.counts.size() - 1)];
    }
  }
  h.total = kept.size();
  if (kept.empty()) return h;
  h.mean = std::accumulate(kept.begin(), kept.end(), 0.0) / static_cast<double>(kept.size());
  std::sort(kept.begin(), kept.end());
  h.median = Quantile(kept, 0.5);
  return h;
}

double HistogramUpper(const std::vector<double>& values) {
  std::vector<double> sorted;
  for (const double v : values) {
    if (v >= 0) sorted.push_back(v);
  }
  std::sort(sorted.begin(), sorted.end());
  const double p99 = Quantile(sorted, 0.99);
  if (!(p99 > 0)) return 1;
  const double power = std::pow(10, std::floor(std::log10(p99)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * power >= p99 * (1 - 1e-12)) return m * power;
  }
  return 10 * power;
}

std::string HistogramSvg(const Histogram& h, const std::string& x_label) {
  const std::size_t bins = h.counts.size();
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  const double bar = plot_w / static_cast<double>(bins + kGap + 1);  // the overflow bar apart
  const double total = std::max<double>(1, static_cast<double>(h.total));
  std::size_t highest = h.overflow;
  for (const std::size_t c : h.counts) highest = std::max(highest, c);
  const double top = std::max(1.0, std::ceil(100.0 * static_cast<double>(highest) / total));
  const auto y = [&](double percent) { return kTop + plot_h * (1 - percent / top); };
  const auto x = [&](double value) { return kLeft + value / h.upper * bar * bins; };
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" +
                    Num(kWidth) + "\" height=\"" + Num(kHeight) + "\" viewBox=\"0 0 " +
                    Num(kWidth) + " " + Num(kHeight) +
                    "\" font-family=\"sans-serif\" font-size=\"12\">\n" +
                    Rect(0, 0, kWidth, kHeight, "white");
  for (std::size_t b = 0; b <= bins; ++b) {
    const std::size_t count = b < bins ? h.counts[b] : h.overflow;
    const double percent = 100.0 * static_cast<double>(count) / total;
    const double left = kLeft + static_cast<double>(b < bins ? b : bins + kGap) * bar;
    svg += Rect(left, y(percent), bar * 0.9, y(0) - y(percent), b < bins ? "#4682b4" : "#d62728");
  }
  svg += "<line x1=\"" + Num(kLeft) + "\" x2=\"" + Num(kLeft + plot_w) + "\" y1=\"" + Num(y(0)) +
         "\" y2=\"" + Num(y(0)) + "\" stroke=\"black\"/>\n" +
         VerticalLine(kLeft, kTop, y(0), "stroke=\"black\"");
  for (int t = 0; t <= 4; ++t) {
    svg += Text(x(h.upper * t / 4), y(0) + 16, "middle", Num(h.upper * t / 4, 4));
  }
  svg += Text(kLeft + (static_cast<double>(bins + kGap) + 0.45) * bar, y(0) + 16, "middle",
              "&#8805;" + Num(h.upper, 4));
  svg += Text(kLeft - 6, y(top) + 4, "end", Num(top) + " %") + Text(kLeft - 6, y(0) + 4, "end", "0");
  svg += Text(kLeft + plot_w / 2, kHeight - 10, "middle", Escape(x_label));
  if (h.total > 0) {
    svg += VerticalLine(x(std::min(h.mean, h.upper)), kTop, y(0),
                        "stroke=\"black\" stroke-dasharray=\"6,3\"");
    svg += VerticalLine(x(std::min(h.median, h.upper)), kTop, y(0),
                        "stroke=\"black\" stroke-dasharray=\"2,3\"");
  }
  svg += Text(kWidth - kRight, kTop + 12, "end",
              "n = " + std::to_string(h.total) + ", mean " + Num(h.mean, 3) + " (dashed), median " +
                  Num(h.median, 3) + " (dotted)");
  return svg + "</svg>\n";
}

}  // namespace benthic
