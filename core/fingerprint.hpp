#pragma once
// FNV-1a, 64 bit (offset basis 0xcbf29ce484222325, prime 0x100000001b3): a tiny, stable hash
// for telling inputs apart (checkpoints, context blocks), not for security.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace walker {

inline std::uint64_t fnv1a_64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// 16 lowercase hex digits of fnv1a_64(bytes).
inline std::string fingerprint_hex(std::string_view bytes) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a_64(bytes)));
  return hex;
}

}  // namespace walker
