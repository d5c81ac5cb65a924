#pragma once
// FNV-1a 64-bit hash of bytes as 16 hex digits: which exact file a result was made from
// (reports, checkpoints). Not cryptographic; a change of any byte changes it.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace spud {

inline std::string contentHashHex(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace spud
