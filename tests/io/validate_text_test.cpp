// Raw-text checks of a case file (io/validate_text.cpp): UTF-8 well-formedness per Unicode 15,
// Table 3-7, and the size bound.
#include <gtest/gtest.h>

#include <string>

#include "io/validate_text.hpp"

namespace seatsim {
namespace validate_text_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace validate_text_test;
namespace validate_text_test {

TEST(Utf8, WellFormedTextPasses) {
  EXPECT_FALSE(first_invalid_utf8("name: plain ascii\n"));
  EXPECT_FALSE(first_invalid_utf8("name: \xC3\xA9t\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\x80\n"));  // é, €, U+1F680
  EXPECT_FALSE(first_invalid_utf8(""));
}

TEST(Utf8, IllFormedSequencesAreLocated) {
  // Table 3-7's exclusions: a lone continuation byte, overlong forms, surrogates, > U+10FFFF,
  // a truncated sequence.
  for (const std::string bad : {"\x80", "\xC0\xAF", "\xE0\x80\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82"}) {
    const auto e = first_invalid_utf8("a: 1\nname: x" + bad + "\n");
    ASSERT_TRUE(e) << "accepted " << bad.size() << " bytes";
    EXPECT_EQ(e->mark.line, 2);
    EXPECT_EQ(e->mark.column, 8);
    EXPECT_EQ(e->offset, 12u);
  }
}

TEST(CaseText, TooLargeAndNotUtf8AreCaseErrors) {
  EXPECT_THROW(check_case_text(std::string(kMaxCaseFileBytes + 1, 'x'), "big.yaml"), CaseError);
  EXPECT_NO_THROW(check_case_text(std::string(1000, 'x'), "small.yaml"));
  try {
    check_case_text("name: \xFF\n", "bad.yaml");
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.yaml:1:7: the file is not UTF-8 text: invalid byte 0xFF");
  }
}

}  // namespace
}  // namespace seatsim
