// Replays the case-loader fuzzer's seed corpus and every finding it made (tests/fuzz/corpus/,
// tests/fuzz/regressions/) through the fuzzer's own code: each must load or be refused with a
// CaseError, never throw anything else (in the sanitizer build: never trip ASan or UBSan).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../fuzz/load_case_input.hpp"

namespace seatsim {
namespace fuzz_regression_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace fuzz_regression_test;
namespace fuzz_regression_test {

const std::filesystem::path kFuzz = std::filesystem::path(SEATSIM_SOURCE_DIR) / "tests/fuzz";

int replay(const std::filesystem::path& dir, int& loaded) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".md") continue;
    std::ifstream in(e.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    bool ok = false;
    EXPECT_NO_THROW(ok = load_case_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())) << e.path();
    loaded += ok;
    ++n;
  }
  return n;
}

TEST(FuzzRegression, SeedCorpusLoads) {
  int loaded = 0;
  const int n = replay(kFuzz / "corpus", loaded);
  EXPECT_GE(n, 4);
  EXPECT_EQ(loaded, n) << "every seed is a valid case, so the fuzzer starts from inputs that get deep";
}

TEST(FuzzRegression, FindingsLoadOrAreRefused) {
  int loaded = 0;
  replay(kFuzz / "regressions", loaded);
}

}  // namespace
}  // namespace seatsim
