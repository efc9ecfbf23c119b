#pragma once
// Loop counts of the tests that repeat one computation millions of times over random or
// exhaustive inputs: the full count in an ordinary build, a tenth under AddressSanitizer (the
// second stage of `make test`, tools/test.sh), where each iteration costs ~10x. The sanitizers
// check the same code on the first iterations as on the last; the full count still runs in the
// Release stage, so no input of the full sweep goes unchecked there.
namespace seatsim::test {

#if defined(__SANITIZE_ADDRESS__)  // GCC
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)  // clang
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

// full, or a tenth of it (at least 1) under the sanitizers.
constexpr long sanitizer_share(long full) { return kSanitized ? (full / 10 > 0 ? full / 10 : 1) : full; }

}  // namespace seatsim::test
