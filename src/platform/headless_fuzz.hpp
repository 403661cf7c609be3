// The UI fuzz run of the headless binary (see headless_fuzz.cpp).
#pragma once

#include <cstdint>

namespace fivebar::platform {

struct FuzzOptions {
  long frames = 100000;
  std::uint32_t seed = 1;
  long checkEvery = 50;  // frames between full state-JSON checks
};

// 0 when every frame kept a valid, finite state; 1 otherwise (messages on stderr).
int runUiFuzz(const FuzzOptions& opt);

}  // namespace fivebar::platform
