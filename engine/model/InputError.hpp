// InputError: bad input from a user (file, field, object, option). The CLI prints what() as one
// line on stderr and exits with code 2; nothing is written. Messages name the file and the
// field or object, e.g. "inst.json: objects[3] (id 7): overlaps object id 2".
#pragma once
#include <stdexcept>
#include <string>

namespace mrcr {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace mrcr
