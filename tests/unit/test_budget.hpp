// How much of a randomised test's case budget a build runs. Under ASan + UBSan at -O1 the
// tests run 15-70x slower than in Release (the session property test: 9.6 s -> 150 s). The
// sanitizers look for memory and undefined-behaviour errors along the code paths, which a
// quarter of the random cases reaches too, so the sanitizer build runs a quarter; Release
// runs every case, and the numbers each test asserts are the same in both.
#pragma once

namespace fivebar::test {

#ifdef FIVEBAR_SANITIZED
constexpr int kBudgetShare = 4;
#else
constexpr int kBudgetShare = 1;
#endif

constexpr int budget(int cases) { return cases / kBudgetShare > 0 ? cases / kBudgetShare : 1; }

}  // namespace fivebar::test
