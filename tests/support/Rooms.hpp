// Small hand-made instances for tests: an empty 10 x 10 room with the generator's defaults
// (south exit at 5, width 1, capacity 1; r = 0.3, v = 1, pick = drop = 5, reach 0.1) and helpers
// to place boxes. The pocket is the paper's Fig. 3 situation: a U of walls-of-boxes whose mouth one
// box closes, with a prize inside.
#pragma once
#include "engine/model/Instance.hpp"
#include "tests/support/TestInstances.hpp"

namespace mrcr::test {

inline Instance emptyRoom(double w = 10, double h = 10) {
  Instance in = emptyInstance(w, h);
  in.name = "room";
  in.robot.pick_time = in.robot.drop_time = w / 2;
  return in;
}

inline int addBox(Instance& in, double x, double y, double length, double width, double yaw = 0) {
  in.objects.push_back(makeObject(in.size(), {x, y}, length, width, yaw));
  return in.objects.back().id;
}

// A pocket open to the south: side walls of boxes at x = 3.9 and x = 6.1 (y 5.6..8.2), a back
// wall at y = 8.1, the prize (index 3) at (5, 7), the mouth closed by a plug (index 4) just below
// the side walls. Gaps between the boxes are 0.05 m, far too narrow for a robot.
// Returns the room; indices: 0 left wall, 1 right wall, 2 back wall, 3 prize, 4 plug.
inline Instance pocketRoom() {
  Instance in = emptyRoom();
  in.name = "pocket";
  addBox(in, 3.9, 6.9, 2.6, 0.2, 1.5707963267948966);  // left wall, vertical
  addBox(in, 6.1, 6.9, 2.6, 0.2, 1.5707963267948966);  // right wall
  addBox(in, 5.0, 8.1, 1.9, 0.2);                      // back wall
  addBox(in, 5.0, 7.0, 0.4, 0.2);                      // prize
  addBox(in, 5.0, 5.45, 2.3, 0.2);                     // plug across the mouth
  return in;
}

}  // namespace mrcr::test
