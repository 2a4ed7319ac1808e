// Names and one-line descriptions of validator violations (Violation.hpp).
#include "tools/validate/Violation.hpp"

#include <cmath>
#include <sstream>

namespace mrcr {

const char* toString(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::InstanceName: return "instance-name";
    case ViolationKind::RobotCount: return "robot-count";
    case ViolationKind::LowerBound: return "lower-bound";
    case ViolationKind::StatusCarriesTrips: return "status-carries-trips";
    case ViolationKind::RobotIndex: return "robot-index";
    case ViolationKind::ExitIndex: return "exit-index";
    case ViolationKind::UnknownObject: return "unknown-object";
    case ViolationKind::ObjectTwice: return "object-twice";
    case ViolationKind::ObjectNever: return "object-never";
    case ViolationKind::EmptyLeg: return "empty-leg";
    case ViolationKind::PathStart: return "path-start";
    case ViolationKind::PathEnd: return "path-end";
    case ViolationKind::TimeOrder: return "time-order";
    case ViolationKind::TooFast: return "too-fast";
    case ViolationKind::OutsideBox: return "outside-box";
    case ViolationKind::GraspReach: return "grasp-reach";
    case ViolationKind::PickTooShort: return "pick-too-short";
    case ViolationKind::ReturnStart: return "return-start";
    case ViolationKind::ReturnEnd: return "return-end";
    case ViolationKind::DropBeforeArrival: return "drop-before-arrival";
    case ViolationKind::DropTooShort: return "drop-too-short";
    case ViolationKind::ExitCapacity: return "exit-capacity";
    case ViolationKind::TripOverlap: return "trip-overlap";
    case ViolationKind::NegativeTime: return "negative-time";
    case ViolationKind::Collision: return "collision";
    case ViolationKind::Makespan: return "makespan";
    case ViolationKind::Separation: return "separation";
  }
  return "unknown";
}

std::string describe(const Violation& v) {
  std::ostringstream out;
  if (v.trip >= 0) {
    out << "trip " << v.trip << " (robot " << v.robot << ", object " << v.object << ")";
  } else if (v.object >= 0) {
    out << "object " << v.object;
  } else {
    out << "plan";
  }
  if (!std::isnan(v.time)) out << " t=" << v.time;
  out << ": " << toString(v.kind);
  if (!v.detail.empty()) out << ": " << v.detail;
  return out.str();
}

}  // namespace mrcr
