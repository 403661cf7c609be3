#include "ui/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fivebar::ui {

std::string tickLabel(double v, double step) {
  const int decimals = step > 0.0 && std::isfinite(step) ? std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9))) : 0;
  const double r = std::round(v / step) * step;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 12), r == 0.0 ? 0.0 : r);  // no "-0"
  return buf;
}

std::vector<Tick> layoutTicks(double lo, double hi, double lengthPx,
                              const std::function<double(const std::string&)>& measure, double gapPx,
                              int maxTicks) {
  std::vector<Tick> out;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || !(lengthPx > 0.0) || maxTicks < 1) return out;
  const double span = hi - lo;
  // Candidate steps from span/maxTicks upward.
  double step = std::pow(10.0, std::floor(std::log10(span / maxTicks)));
  const double mult[3] = {1.0, 2.0, 5.0};
  for (int tries = 0; tries < 40; ++tries) {
    for (double m : mult) {
      const double s = step * m;
      if (span / s > maxTicks + 1e-9) continue;
      std::vector<Tick> t;
      for (double k = std::ceil(lo / s - 1e-9); k * s <= hi + 1e-9 * s; k += 1.0) {
        Tick tk;
        tk.value = k * s;
        tk.pos = (tk.value - lo) / span * lengthPx;
        tk.label = tickLabel(tk.value, s);
        tk.extent = measure(tk.label);
        t.push_back(tk);
      }
      bool fits = true;
      for (std::size_t i = 1; i < t.size() && fits; ++i)
        fits = t[i - 1].pos + 0.5 * t[i - 1].extent + gapPx <= t[i].pos - 0.5 * t[i].extent;
      if (fits) return t;
    }
    step *= 10.0;
  }
  return out;
}

}  // namespace fivebar::ui
