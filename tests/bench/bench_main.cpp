// fivebar_bench [--json FILE] [--filter SUBSTRING]: runs every registered benchmark,
// prints a table (figure, value, target, pass/fail, baseline, ratio) and writes JSON.
#include "bench.hpp"

#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

namespace fivebar::bench {
namespace {
std::vector<std::pair<const char*, BenchFn>>& registry() {
  static std::vector<std::pair<const char*, BenchFn>> r;
  return r;
}
}  // namespace
bool registerBench(const char* name, BenchFn fn) {
  registry().emplace_back(name, fn);
  return true;
}
}  // namespace fivebar::bench

int main(int argc, char** argv) {
  using namespace fivebar::bench;
  const char* jsonPath = nullptr;
  const char* filter = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json") && i + 1 < argc) jsonPath = argv[++i];
    else if (!std::strcmp(argv[i], "--filter") && i + 1 < argc) filter = argv[++i];
    else { std::fprintf(stderr, "usage: fivebar_bench [--json FILE] [--filter TEXT]\n"); return 2; }
  }
#ifdef __EMSCRIPTEN__
  const char* platform = "wasm";
#else
  const char* platform = "native";
#endif
  std::vector<Figure> all;
  for (auto& [name, fn] : registry()) {
    if (filter && !std::strstr(name, filter)) continue;
    for (Figure& f : fn()) all.push_back(std::move(f));
  }
  std::printf("%-34s %14s %-8s %12s %-5s %14s %8s\n", "figure", "value", "unit", "target", "ok",
              "baseline", "ratio");
  for (const Figure& f : all) {
    const bool hasTarget = f.target != 0.0;
    const bool pass = !hasTarget || (f.higherIsBetter ? f.value >= f.target : f.value <= f.target);
    char base[64] = "", ratio[32] = "";
    if (!f.baselineName.empty()) {
      std::snprintf(base, sizeof base, "%.4g", f.baseline);
      std::snprintf(ratio, sizeof ratio, "%.3g", f.baseline != 0.0 ? f.value / f.baseline : 0.0);
    }
    char target[32] = "-";
    if (hasTarget) std::snprintf(target, sizeof target, "%s%.4g", f.higherIsBetter ? ">=" : "<=", f.target);
    std::printf("%-34s %14.5g %-8s %12s %-5s %14s %8s\n", f.name.c_str(), f.value, f.unit.c_str(),
                target, hasTarget ? (pass ? "pass" : "FAIL") : "", base, ratio);
  }
  if (jsonPath) {
    FILE* out = std::fopen(jsonPath, "w");
    if (!out) { std::fprintf(stderr, "cannot write %s\n", jsonPath); return 1; }
    std::fprintf(out, "{\"platform\":\"%s\",\"figures\":[", platform);
    for (size_t i = 0; i < all.size(); ++i) {
      const Figure& f = all[i];
      std::fprintf(out, "%s{\"name\":\"%s\",\"value\":%.9g,\"unit\":\"%s\",\"target\":%.9g,"
                        "\"higher_is_better\":%s,\"baseline_name\":\"%s\",\"baseline\":%.9g}",
                   i ? "," : "", f.name.c_str(), f.value, f.unit.c_str(), f.target,
                   f.higherIsBetter ? "true" : "false", f.baselineName.c_str(), f.baseline);
    }
    std::fprintf(out, "]}\n");
    std::fclose(out);
  }
  return 0;
}
