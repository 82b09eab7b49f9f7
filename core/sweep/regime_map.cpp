#include "core/sweep/regime_map.hpp"

#include <algorithm>
#include <cmath>

#include "core/io/line_plot.hpp"
#include "core/io/png_writer.hpp"

namespace drum::sweep {

namespace {

constexpr int kPlotW = 820, kPlotH = 600, kLegendW = 300;
constexpr double kBarY0 = 1.04, kBarDy = 0.035;  // bars stacked above fill = 1

io::Series boundary_line(double fr) {
  io::Series s;
  s.x = {fr, fr};
  s.y = {0.0, 1.0};
  s.colour = io::colours::grey;
  s.marker = io::Marker::None;
  return s;
}

bool mellmann_name(const std::string& k) {
  for (const auto& m : mellmann_ranges())
    if (k == m.name) return true;
  return false;
}

// The regimes of finished cases that are none of Mellmann's ("unknown" of
// a run that could not classify its flow), for the legend.
std::string other_names(const std::vector<CaseRow>& rows) {
  std::string names;
  for (const CaseRow& r : rows) {
    if (r.record.state != CaseState::finished || mellmann_name(r.regime)) continue;
    const std::string n = r.regime.empty() ? "none" : r.regime;
    if (("," + names + ",").find("," + n + ",") == std::string::npos) names += (names.empty() ? "" : ",") + n;
  }
  return names;
}

// Marker series of the cases whose regime (or state) is `key`.
io::Series case_series(const std::vector<CaseRow>& rows, const std::string& key, io::Rgb colour, io::Marker m) {
  io::Series s;
  s.colour = colour;
  s.marker = m;
  s.line = false;
  for (const CaseRow& r : rows) {
    std::string k = r.regime;
    if (r.record.state == CaseState::failed) k = "failed";
    else if (r.record.state != CaseState::finished) k = "no result";
    else if (!mellmann_name(k)) k = "other";
    if (k != key) continue;
    s.x.push_back(r.froude);
    s.y.push_back(r.c.fill);
  }
  return s;
}

struct LegendEntry {
  std::string label;
  io::Rgb colour;
  io::Marker marker;
  int count;
  bool bar;  // a Mellmann regime: its bar has this colour
};

void draw_legend(io::Canvas& c, const std::vector<LegendEntry>& entries) {
  const int x0 = kPlotW + 10;
  int y = 60;
  c.text(x0, y, "regime (cases)", io::colours::black, 2);
  y += 30;
  for (const auto& e : entries) {
    if (e.bar) c.line(x0, y + 7.5, x0 + 20, y + 7.5, e.colour, 2.0);
    c.marker(x0 + 10, y + 7, e.marker, e.colour, 11);
    c.text(x0 + 28, y, e.label + " (" + std::to_string(e.count) + ")", io::colours::black, 2);
    y += 26;
  }
  y += 14;
  for (const char* line : {"bars above fill 1:", "Mellmann's Fr ranges", "grey lines: their", "boundaries",
                           "Fr = Omega^2 R / g"}) {
    c.text(x0, y, line, io::colours::dark_grey, 2);
    y += 22;
  }
}

}  // namespace

const std::vector<RegimeRange>& mellmann_ranges() {
  static const std::vector<RegimeRange> r = {{"slumping", 1e-5, 1e-3, io::colours::blue},
                                             {"rolling", 1e-4, 1e-2, io::colours::green},
                                             {"cascading", 1e-3, 1e-1, io::colours::orange},
                                             {"cataracting", 1e-1, 1.0, io::colours::red},
                                             {"centrifuging", 1.0, 10.0, io::colours::purple}};
  return r;
}

io::Canvas draw_regime_map(const std::vector<CaseRow>& rows, const std::string& title) {
  io::LinePlot p;
  p.title = title;
  p.x_label = "Froude number Omega^2 R / g";
  p.y_label = "fill";
  p.log_x = true;
  p.width = kPlotW;
  p.height = kPlotH;
  double fr_max = 10;
  for (const CaseRow& r : rows)
    if (std::isfinite(r.froude) && r.froude > 0) fr_max = std::max(fr_max, r.froude);
  const auto& ranges = mellmann_ranges();
  for (std::size_t n = 0; n < ranges.size(); ++n) {
    io::Series bar;
    const double y = kBarY0 + kBarDy * double(n);
    bar.x = {ranges[n].fr_lo, n + 1 == ranges.size() ? fr_max : ranges[n].fr_hi};
    bar.y = {y, y};
    bar.colour = ranges[n].colour;
    bar.marker = io::Marker::None;
    p.series.push_back(bar);
  }
  for (double fr : {1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0}) p.series.push_back(boundary_line(fr));
  std::vector<LegendEntry> legend;
  auto add = [&](const std::string& key, io::Rgb colour, io::Marker m, bool always, std::string label) {
    io::Series s = case_series(rows, key, colour, m);
    if (s.x.empty() && !always) return;
    legend.push_back({label, colour, m, static_cast<int>(s.x.size()), always && key != "failed"});
    p.series.push_back(std::move(s));
  };
  for (const auto& r : ranges) add(r.name, r.colour, io::Marker::Circle, true, r.name);
  add("other", io::colours::brown, io::Marker::Triangle, false, "other: " + other_names(rows));
  add("failed", io::colours::black, io::Marker::Cross, true, "failed");
  add("no result", io::colours::dark_grey, io::Marker::Square, false, "no result");
  const io::Canvas plot = io::draw_line_plot(p);
  io::Canvas c(kPlotW + kLegendW, kPlotH);
  for (int y = 0; y < kPlotH; ++y)
    for (int x = 0; x < kPlotW; ++x) c.set(x, y, plot.get(x, y));
  draw_legend(c, legend);
  return c;
}

void write_regime_map(const std::string& path, const std::vector<CaseRow>& rows, const std::string& title) {
  io::write_png(path, draw_regime_map(rows, title));
}

}  // namespace drum::sweep
