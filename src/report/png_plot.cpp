#include "report/png_plot.hpp"

#include <plplot/plplot.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "report/plot_axis.hpp"

namespace seatsim {
namespace {

// Series colours: those of report.html (web/src/plots.js kPalette), so a PNG and the page agree.
constexpr std::array<std::array<int, 3>, 10> kPalette = {{{31, 119, 180}, {214, 39, 40}, {44, 160, 44},
                                                          {148, 103, 189}, {255, 127, 14}, {23, 190, 207},
                                                          {140, 86, 75}, {227, 119, 194}, {127, 127, 127},
                                                          {188, 189, 34}}};
// cmap0 slots: 0 background, 1 ink, 2 grid, 3 HIC band, 4 limit line, 5.. series.
constexpr PLINT kInk = 1, kGrid = 2, kBand = 3, kLimit = 4, kFirstSeries = 5;

// PLplot reads '#' as its escape character; data text shows it as written.
std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

// plline over each run of finite points, so a NaN is a gap (as in report.html).
void line_with_gaps(const std::vector<double>& t, const std::vector<double>& v) {
  std::vector<PLFLT> xs, ys;
  auto flush = [&] {
    if (xs.size() >= 2) plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    xs.clear();
    ys.clear();
  };
  for (std::size_t i = 0; i < std::min(t.size(), v.size()); ++i) {
    if (std::isfinite(v[i]) && std::isfinite(t[i])) {
      xs.push_back(t[i]);
      ys.push_back(v[i]);
    } else {
      flush();
    }
  }
  flush();
}

// Solid for the first ten series, then PLplot's dash patterns 3.., so no two series look alike
// (2 is kept for the limit line).
PLINT line_style(std::size_t k) { return k < kPalette.size() ? 1 : static_cast<PLINT>(3 + (k / kPalette.size() - 1) % 6); }

// Tick labels: up to 6 significant figures in plain notation (PLplot's default moves a common
// power of ten into a separate "(x10^4)" label, easy to misread on a slide).
void tick_label(PLINT, PLFLT value, char* label, PLINT length, PLPointer) {
  if (std::abs(value) < 1e-12) value = 0.0;  // no "-0"
  std::snprintf(label, static_cast<std::size_t>(length), "%.6g", value);
}

// Ends the stream even when drawing stops early, so the next plot starts clean.
struct StreamGuard {
  ~StreamGuard() { plend1(); }
};

}  // namespace

bool png_device_available() {
  std::array<const char*, 128> menu{}, names{};
  const char** m = menu.data();
  const char** n = names.data();
  PLINT count = static_cast<PLINT>(names.size());
  plgFileDevs(&m, &n, &count);
  for (PLINT i = 0; i < count; ++i) {
    if (n[i] && std::strcmp(n[i], "pngcairo") == 0) return true;
  }
  return false;
}

void draw_png_plot(const PlotSpec& spec, const std::vector<double>& time, const std::string& heading,
                   const std::filesystem::path& file, const PngSize& size) {
  // Axis ranges from the data (and the limit line, which must show; the band need not).
  std::vector<double> ys;
  for (const auto& s : spec.series) ys.insert(ys.end(), s.values.begin(), s.values.end());
  if (spec.level) ys.push_back(spec.level->value);
  const AxisRange y = nice_axis(ys);
  double t0 = time.empty() ? 0.0 : time.front(), t1 = time.empty() ? 1.0 : time.back();
  if (!(t1 > t0)) t1 = t0 + 1e-3;
  AxisRange x = nice_axis(t0, t1, 0.0);  // time: ticks from the 1-2-5 step, ends at the run's
  x.lo = t0;
  x.hi = t1;

  PLINT stream = 0;
  plmkstrm(&stream);
  StreamGuard guard;
  plsdev("pngcairo");
  plsfnam(file.string().c_str());
  plspage(0.0, 0.0, size.width, size.height, 0, 0);
  plscmap0n(kFirstSeries + static_cast<PLINT>(kPalette.size()));
  plscol0(0, 255, 255, 255);
  plscol0(kInk, 0, 0, 0);
  plscol0(kGrid, 210, 210, 210);
  plscol0a(kBand, 255, 170, 0, 0.25);
  plscol0(kLimit, 204, 0, 0);
  for (std::size_t k = 0; k < kPalette.size(); ++k) {
    plscol0(kFirstSeries + static_cast<PLINT>(k), kPalette[k][0], kPalette[k][1], kPalette[k][2]);
  }
  plinit();
  pladv(0);
  plschr(0.0, 0.9);
  plvpor(0.12, 0.74, 0.11, 0.86);
  plwind(x.lo, x.hi, y.lo, y.hi);

  if (spec.band) {  // HIC window, under the grid and the curves
    const double a = std::clamp(spec.band->t1, x.lo, x.hi), b = std::clamp(spec.band->t2, x.lo, x.hi);
    if (b > a) {
      PLFLT bx[4] = {a, b, b, a}, by[4] = {y.lo, y.lo, y.hi, y.hi};
      plcol0(kBand);
      plfill(4, bx, by);
    }
  }
  plcol0(kGrid);
  plwidth(1.0);
  plbox("g", x.step, 0, "g", y.step, 0);
  plcol0(kInk);
  plslabelfunc(tick_label, nullptr);
  plbox("bcnsto", x.step, 2, "bcnstvo", y.step, 2);
  if (y.lo < 0.0 && y.hi > 0.0) {  // the zero line
    PLFLT zx[2] = {x.lo, x.hi}, zy[2] = {0.0, 0.0};
    plline(2, zx, zy);
  }
  plwidth(2.0);
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    plcol0(kFirstSeries + static_cast<PLINT>(k % kPalette.size()));
    pllsty(line_style(k));
    line_with_gaps(time, spec.series[k].values);
  }
  pllsty(1);
  if (spec.level) {
    PLFLT lx[2] = {x.lo, x.hi}, ly[2] = {spec.level->value, spec.level->value};
    plcol0(kLimit);
    pllsty(2);
    plline(2, lx, ly);
    pllsty(1);
  }
  plwidth(1.0);
  plschr(0.0, 0.75);
  const double dy = y.hi - y.lo, dx = x.hi - x.lo;
  if (spec.band) {  // its label at the top of the band, on the side with room
    const bool right = spec.band->t1 > x.lo + 0.6 * dx;
    plcol0(kInk);
    plptex(right ? std::min(spec.band->t2, x.hi) : std::max(spec.band->t1, x.lo) + 0.005 * dx, y.hi - 0.04 * dy, 1.0,
           0.0, right ? 1.0 : 0.0, escaped(spec.band->label).c_str());
  }
  if (spec.level) {
    plcol0(kLimit);
    plptex(x.lo + 0.01 * dx, spec.level->value + (spec.level->value - y.lo > 0.08 * dy ? 0.02 : -0.05) * dy, 1.0, 0.0,
           0.0, escaped(spec.level->label).c_str());
  }
  plschr(0.0, 0.9);
  plcol0(kInk);
  // The y label clear of the widest tick label (digits are about 0.6 character heights wide).
  std::size_t widest = 1;
  for (double v = y.lo; v <= y.hi + 0.5 * y.step; v += y.step) {
    char buf[32];
    tick_label(PL_Y_AXIS, v, buf, sizeof buf, nullptr);
    widest = std::max(widest, std::strlen(buf));
  }
  pllab("time (s)", "", "");
  plmtex("l", 2.0 + 0.85 * static_cast<double>(widest), 0.5, 0.5, escaped(spec.y_label).c_str());
  plmtex("t", 1.2, 0.0, 0.0, escaped(spec.title).c_str());
  plschr(0.0, 0.7);
  plmtex("t", 3.4, 0.0, 0.0, escaped(heading).c_str());

  // Legend, outside on the right: one entry per series, then the band and the limit line.
  std::vector<std::string> text;
  std::vector<PLINT> opt, colours, styles, box_patterns;
  std::vector<PLFLT> widths, box_scales, box_widths;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    text.push_back(escaped(spec.series[k].label));
    opt.push_back(PL_LEGEND_LINE);
    colours.push_back(kFirstSeries + static_cast<PLINT>(k % kPalette.size()));
    styles.push_back(line_style(k));
  }
  if (spec.band) {
    text.push_back("HIC window");
    opt.push_back(PL_LEGEND_COLOR_BOX);
    colours.push_back(kBand);
    styles.push_back(1);
  }
  if (spec.level) {
    text.push_back("limit");
    opt.push_back(PL_LEGEND_LINE);
    colours.push_back(kLimit);
    styles.push_back(2);
  }
  const std::size_t n = text.size();
  widths.assign(n, 2.0);
  box_patterns.assign(n, 0);
  box_scales.assign(n, 0.8);
  box_widths.assign(n, 1.0);
  std::vector<const char*> ctext;
  for (const auto& s : text) ctext.push_back(s.c_str());
  std::vector<PLINT> text_colours(n, kInk);
  PLFLT lw = 0.0, lh = 0.0;
  plschr(0.0, 0.8);
  pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE,
           0.02, 0.0, 0.06, 0, kGrid, 1, 0, 0, static_cast<PLINT>(n), opt.data(), 0.8, 0.85, 2.0, 0.0,
           text_colours.data(), ctext.data(), colours.data(), box_patterns.data(), box_scales.data(), box_widths.data(),
           colours.data(), styles.data(), widths.data(), nullptr, nullptr, nullptr, nullptr);
}

}  // namespace seatsim
