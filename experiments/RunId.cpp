// Run and sweep ids: FNV-1a over canonical JSON (see RunId.hpp).
#include "experiments/RunId.hpp"

#include <cstdio>

namespace mrcr::runner {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;  // FNV offset basis
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ull;  // FNV prime
  }
  return hash;
}

std::string canonicalId(const nlohmann::json& value) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(value.dump())));
  return hex;
}

}  // namespace mrcr::runner
