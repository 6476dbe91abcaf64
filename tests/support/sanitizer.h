#pragma once

// Whether this test binary is a sanitizer build's (scripts/test's second pass: -O0 with
// AddressSanitizer and UndefinedBehaviorSanitizer, where Eigen's numerics run 20-80x slower;
// its third pass: -O1 with ThreadSanitizer, some 5-15x slower). The longest tests then run a
// fixed, documented part of their work (README "Tests"); the normal build always runs all of it.

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ARMTUNE_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ARMTUNE_SANITIZED 1
#endif
#endif
#ifndef ARMTUNE_SANITIZED
#define ARMTUNE_SANITIZED 0
#endif

namespace armtune::test {

inline constexpr bool kSanitized = ARMTUNE_SANITIZED != 0;

} // namespace armtune::test
