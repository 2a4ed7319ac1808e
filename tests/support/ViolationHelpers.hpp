// Reading a ValidationReport in tests: the set of violated rules, and every violation as the
// lines `mrcr validate` would print (for INFO on failure).
#pragma once
#include <set>
#include <string>

#include "tools/validate/Validator.hpp"

namespace mrcr::test {

inline std::set<ViolationKind> kindsOf(const ValidationReport& report) {
  std::set<ViolationKind> kinds;
  for (const Violation& v : report.violations) kinds.insert(v.kind);
  return kinds;
}

inline std::string lines(const ValidationReport& report) {
  std::string out;
  for (const Violation& v : report.violations) out += describe(v) + "\n";
  return out;
}

}  // namespace mrcr::test
