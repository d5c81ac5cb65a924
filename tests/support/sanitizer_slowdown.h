#pragma once
// The sanitizer build (-fsanitize=address,undefined) runs the same code several times
// slower. Waits for background work scale with this factor there, so a test fails on a
// wrong result, never on the sanitizer's overhead; limits that are claims of the product
// (cancel within a second) keep their value in the normal build.
namespace spud::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr int kSanitizerSlowdown = 10;
#else
inline constexpr int kSanitizerSlowdown = 1;
#endif

}  // namespace spud::test
