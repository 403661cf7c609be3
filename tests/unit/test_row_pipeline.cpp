// The command line's row pipeline (io/row_pipeline.hpp): every item reaches the consumer
// once, in order, whatever the chunking; finish() is idempotent; a CSV made through it is the
// one-thread loop's byte for byte.
#include "io/csv.hpp"
#include "io/row_pipeline.hpp"
#include "io/scenario.hpp"
#include "io/simulate_command.hpp"
#include "io/timeline.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

using namespace fivebar;

TEST_CASE("row pipeline: every item once and in order across chunk boundaries") {
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, RowPipeline<int>::kChunk - 1, RowPipeline<int>::kChunk,
                              RowPipeline<int>::kChunk + 1, std::size_t{10007}}) {
    std::vector<int> seen;
    std::vector<std::thread::id> threads;
    {
      RowPipeline<int> pipe([&](const std::vector<int>& chunk) {
        threads.push_back(std::this_thread::get_id());
        seen.insert(seen.end(), chunk.begin(), chunk.end());
      });
      for (std::size_t i = 0; i < n; ++i) pipe.push(static_cast<int>(i));
      pipe.finish();
      pipe.finish();  // a second finish does nothing
    }
    REQUIRE(seen.size() == n);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(seen[i] == static_cast<int>(i));
    // chunks of kChunk items: the consumer was called ceil(n / kChunk) times
    REQUIRE(threads.size() == (n + RowPipeline<int>::kChunk - 1) / RowPipeline<int>::kChunk);
  }
}

TEST_CASE("row pipeline: simulate's CSV equals the one-thread loop's") {
  ScenarioParse p = loadScenarioFile(FIVEBAR_SOURCE_DIR "/tests/bench/pid_20s_1khz.json");
  REQUIRE(p.ok);
  p.scenario.duration = 9.0;  // 9001 rows, the force at 8 s: 35 hand-overs and a partial chunk
  std::string expected = std::string(kCsvHeader) + "\n";
  CsvRowWriter rows;
  REQUIRE(runScenario(p.scenario, [&](const Model& m, const State& s) { rows.append(expected, observe(m, s)); }).ok);

  const std::string path = "row_pipeline_test_scenario.json";
  {
    std::ofstream f(path);
    f << serialiseScenario(p.scenario);
  }
  std::ostringstream out, err;
  const int rc = runSimulateCommand({"simulate", "--scenario", path}, out, err);
  std::remove(path.c_str());
  INFO(err.str());
  REQUIRE(rc == 0);
  REQUIRE(err.str().empty());
  REQUIRE(out.str().size() == expected.size());
  REQUIRE(out.str() == expected);
}
