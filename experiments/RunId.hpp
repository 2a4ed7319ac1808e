// Stable identifiers for runs and sweeps ("run id = a hash of its parameters").
// An id is the 64-bit FNV-1a hash of a canonical JSON text, printed as 16 hex digits: the same
// parameters give the same id on every machine, so results from a laptop, a resumed sweep and
// the shards of a cluster job can be matched and merged.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace mrcr::runner {

// FNV-1a, 64 bit. Written by hand (a dozen lines) because the ids need no cryptographic
// strength, only stability and a negligible collision rate for ~10^6 runs.
std::uint64_t fnv1a64(std::string_view bytes);

// 16 lowercase hex digits of fnv1a64(canonical text of `value`). The canonical text is
// nlohmann's compact dump: object keys sorted, numbers printed in their shortest round-trip form.
std::string canonicalId(const nlohmann::json& value);

}  // namespace mrcr::runner
