#include "core/report/density_figure.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/base/text_format.hpp"
#include "core/io/text_escape.hpp"

namespace sfgm {
namespace {

const char* const kColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

// Each scenario's bin, from the sorted densities.
std::map<std::string, int> bins_of(const std::map<std::string, double>& density, int bins) {
  std::vector<std::pair<double, std::string>> sorted;
  for (const auto& [name, d] : density) sorted.emplace_back(d, name);
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const std::size_t b = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, bins)), n);
  std::map<std::string, int> out;
  for (std::size_t k = 0; k < n; ++k) out[sorted[k].second] = static_cast<int>(k * b / n);
  return out;
}

struct Axes {
  double left = 70, width = 660, top = 0, height = 200, x_max = 0.1, x_step = 0.025;
  double x(double d) const { return left + width * d / x_max; }
  double y(double v) const { return top + height * (1.0 - v); }
};

void panel(std::ostringstream& o, const Axes& a, const std::string& label) {
  o << "<rect x=\"" << a.left << "\" y=\"" << a.top << "\" width=\"" << a.width << "\" height=\"" << a.height
    << "\" fill=\"none\" stroke=\"#999\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double v = k / 4.0;
    o << "<line x1=\"" << a.left << "\" x2=\"" << a.left + a.width << "\" y1=\"" << a.y(v) << "\" y2=\"" << a.y(v)
      << "\" stroke=\"#eee\"/><text x=\"" << a.left - 6 << "\" y=\"" << a.y(v) + 4 << "\" text-anchor=\"end\">"
      << fixed_decimals(v, 2) << "</text>\n";
  }
  const int ticks = static_cast<int>(std::lround(a.x_max / a.x_step));
  for (int k = 0; k <= ticks; ++k)
    o << "<text x=\"" << a.x(k * a.x_step) << "\" y=\"" << a.top + a.height + 16 << "\" text-anchor=\"middle\">"
      << fixed_decimals(k * a.x_step, 3) << "</text>\n";
  o << "<text x=\"18\" y=\"" << a.top + a.height / 2 << "\" transform=\"rotate(-90 18 " << a.top + a.height / 2
    << ")\" text-anchor=\"middle\">" << label << "</text>\n";
}

// One method's curve in one panel: the line through its points, a bar per interval.
void curve(std::ostringstream& o, const Axes& a, const std::vector<const DensityPoint*>& points, bool success,
           const std::string& colour, double shift) {
  std::ostringstream line;
  for (const DensityPoint* p : points) {
    const double x = a.x(p->density_per_m2) + shift;
    const double v = success ? p->success.share : p->spl.mean;
    const double lo = success ? p->success.low : std::max(0.0, p->spl.low());
    const double hi = success ? p->success.high : std::min(1.0, p->spl.high());
    line << fixed_decimals(x, 1) << ',' << fixed_decimals(a.y(v), 1) << ' ';
    o << "<line x1=\"" << fixed_decimals(x, 1) << "\" x2=\"" << fixed_decimals(x, 1) << "\" y1=\""
      << fixed_decimals(a.y(lo), 1) << "\" y2=\"" << fixed_decimals(a.y(hi), 1) << "\" stroke=\"" << colour
      << "\" stroke-width=\"1.5\"/>\n<circle cx=\"" << fixed_decimals(x, 1) << "\" cy=\"" << fixed_decimals(a.y(v), 1)
      << "\" r=\"3\" fill=\"" << colour << "\"/>\n";
  }
  o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"" << line.str() << "\"/>\n";
}

}  // namespace

std::vector<DensityPoint> density_points(const std::vector<TrialResult>& trials,
                                         const std::map<std::string, double>& density_of_scenario, int bins) {
  const std::map<std::string, int> bin = bins_of(density_of_scenario, bins);
  std::vector<std::string> methods;
  for (const TrialResult& t : trials)
    if (std::find(methods.begin(), methods.end(), t.method) == methods.end()) methods.push_back(t.method);
  const int bin_count =
      bin.empty() ? 0 : 1 + std::max_element(bin.begin(), bin.end(), [](const auto& a, const auto& b) {
                              return a.second < b.second;
                            })->second;
  std::vector<DensityPoint> out;
  for (const std::string& method : methods)
    for (int b = 0; b < bin_count; ++b) {
      DensityPoint p;
      p.method = method;
      p.bin = b;
      double density_sum = 0.0;
      for (const auto& [name, k] : bin)
        if (k == b) density_sum += density_of_scenario.at(name), ++p.scenarios;
      p.density_per_m2 = p.scenarios ? density_sum / p.scenarios : 0.0;
      std::vector<double> spl;
      int successes = 0;
      for (const TrialResult& t : trials) {
        const auto at = bin.find(t.scenario);
        if (t.method != method || at == bin.end() || at->second != b) continue;
        spl.push_back(t.metrics.spl);
        successes += t.metrics.success ? 1 : 0;
      }
      if (spl.empty()) continue;
      p.trials = static_cast<int>(spl.size());
      p.success = wilson_interval(successes, p.trials);
      p.spl = mean_interval(spl);
      out.push_back(std::move(p));
    }
  return out;
}

std::string density_svg(const std::vector<DensityPoint>& points) {
  const double W = 800, H = 560;
  Axes success, spl;
  double x_max = 0.0;
  for (const DensityPoint& p : points) x_max = std::max(x_max, p.density_per_m2);
  // Round ticks: the first step of 0.005 ... 0.5 people/m^2 that needs at most 6 of them.
  double step = 0.5;
  for (double s : {0.005, 0.01, 0.02, 0.025, 0.05, 0.1, 0.2, 0.25, 0.5})
    if (1.05 * x_max <= 6.0 * s) {
      step = s;
      break;
    }
  success.x_step = spl.x_step = step;
  success.x_max = spl.x_max = x_max > 0.0 ? std::ceil(1.05 * x_max / step) * step : 0.1;
  success.top = 50;
  spl.top = 300;
  std::vector<std::string> methods;
  for (const DensityPoint& p : points)
    if (std::find(methods.begin(), methods.end(), p.method) == methods.end()) methods.push_back(p.method);
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << W / 2
    << "\" y=\"18\" text-anchor=\"middle\">Success and spl against crowd density (95 % "
       "intervals: Wilson, Student t)</text>\n";
  panel(o, success, "success");
  panel(o, spl, "spl");
  o << "<text x=\"" << spl.left + spl.width / 2 << "\" y=\"" << H - 8
    << "\" text-anchor=\"middle\">people per m^2 of free floor (mean of each bin's scenarios)</text>\n";
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const std::string colour = kColours[m % 6];
    std::vector<const DensityPoint*> own;
    for (const DensityPoint& p : points)
      if (p.method == methods[m]) own.push_back(&p);
    const double shift = 4.0 * (static_cast<double>(m) - 0.5 * static_cast<double>(methods.size() - 1));
    curve(o, success, own, true, colour, shift);
    curve(o, spl, own, false, colour, shift);
    const double lx = success.left + 150.0 * static_cast<double>(m);
    o << "<line x1=\"" << lx << "\" y1=\"34\" x2=\"" << lx + 20 << "\" y2=\"34\" stroke=\"" << colour
      << "\" stroke-width=\"3\"/><text x=\"" << lx + 25 << "\" y=\"38\">" << xml_text(methods[m]) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace sfgm
