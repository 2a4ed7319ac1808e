// Instance: the planning model of ../shared/MODEL.md ("Instance"), in memory.
// Objects are addressed by index 0..n-1 everywhere in the engine; `Object::id` is the file's
// id and appears only in files (plans, inspect output, error messages).
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace mrcr {

using Vec2 = Eigen::Vector2d;

// Distance from p to the segment a-b: the one such function of the engine (the generator's
// placement test and the motion layer's segment tests).
double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b);

enum class Side { South, North, West, East };
const char* toString(Side s);

struct Exit {
  Side side = Side::South;
  double offset = 5.0;  // centre of the gap along its wall
  double width = 1.0;
  int capacity = 1;  // robots dropping at the same instant
};

struct RobotSpec {
  double radius = 0.3;
  double max_speed = 1.0;
  double pick_time = 5.0;
  double drop_time = 5.0;
  double reach = 0.1;  // gripper reach g: grasp when dist(centre, rectangle) in [r, r+g]
};

// An oriented rectangle lying on the floor.
struct Object {
  int id = 0;
  Vec2 center{0, 0};
  double length = 0;  // along the yaw direction
  double width = 0;
  double yaw = 0;
  // Corners in counter-clockwise order.
  std::array<Vec2, 4> corners() const;
  // Euclidean distance from p to the (filled) rectangle; 0 inside.
  double distanceTo(const Vec2& p) const;
};

struct Instance {
  std::string name;
  double width = 10;   // W
  double height = 10;  // H
  std::vector<Exit> exits;
  RobotSpec robot;
  std::vector<Object> objects;
  // Static obstacles (MODEL.md "Instance"): oriented rectangles that are never removed and never
  // grasped; their `id` is their index in the file.
  std::vector<Object> obstacles;

  int size() const { return static_cast<int>(objects.size()); }
  int exitCount() const { return static_cast<int>(exits.size()); }
  // MODEL.md "Robots": robot i starts outside, at exit i mod E.
  int startExit(int robot) const { return robot % exitCount(); }
  // The exit's centre moved inward by r: every trip starts and ends here.
  Vec2 home(int exit = 0) const;
  // The exit's centre on its wall.
  Vec2 exitCenter(int exit = 0) const;
  // Index of the object with file id `id`, or -1.
  int indexOfId(int id) const;
};

}  // namespace mrcr
