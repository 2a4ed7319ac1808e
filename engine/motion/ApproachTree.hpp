// ApproachTree: the shortest paths from one home to every vertex of the visibility graph in one
// present set S, grown once and shared by every object of S (paper Sec. V shortest paths; MODEL.md
// "Reachable"), for callers that want d(o, S) of all objects of one S at once (`mrcr inspect`).
//
// Why it is exact. For an object o of S, the A* of ApproachSearch.cpp runs on the graph of S itself
// (o stands in its own approach, so it is the same graph for every o of S). Its answer is the least
// candidate length D(u) + |p - u| over the vertices u it settles and the grasp points p they offer
// (GraspCandidates.hpp), or D(u) for a settled vertex u inside o's band, D(u) being u's
// shortest-path distance from home; and it settles every vertex whose key D(u) + h_o(u) (h_o the
// straight-line bound to the band) is below the best candidate found, which is why its answer is the
// least over all vertices of home's component. So one Dijkstra from home (the same lazy edge
// tests, so each vertex settled with the least of the sums D(parent) + edge length over its free
// edges, as the A* settles it) and, per object, the same candidate tests over the vertices whose
// key is below the best give the same length: length() below. Vertices are visited in order of
// their key (cells first by a lower bound of it), so few beyond the A*'s are tested, and a vertex
// is tested only if its key, computed as the A* computes it, is below the best so far. The A* does
// not search on from a vertex inside the band; the tree does, but every path through such a vertex
// is longer than the vertex's own candidate, so the least is the same. Unreachable (no candidate):
// exactly when the A* exhausts home's component without one.
// Floating point: the two could differ only where two routes to a vertex, or a vertex's key and
// its own candidate, tie to within a rounding, where the A*'s pop order may take the other (a last
// digit at most). tests/test_approach_tree.cpp compares them bit for bit on rooms of 5 to 200
// objects, and `mrcr inspect`'s output is byte for byte what the A* per object gave on the bundled
// large rooms up to n = 2000.
// The tree costs one search of the whole component, about what one A* to the farthest object
// costs; each length() then tests candidates only, with no edge pushed or tested (`mrcr inspect` of
// n = 1000, 4 exits, 10 obstacles: 12 CPU s on a loaded machine, where 4000 A* took 62).
#pragma once
#include <unordered_map>
#include <vector>

#include "engine/motion/GraspTarget.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

class ApproachTree {
 public:
  // `standing`: every polygon present (objects of S and the static obstacles); `home`: the graph
  // vertex the paths start from (VisibilityGraph::homeVertex(exit)).
  ApproachTree(const VisibilityGraph& graph, const ObjectSet& standing, int home);

  // What one object's reads share whatever the home (each tree of one graph and one standing
  // set): the polygons standing near its band, and per vertex tested the least |p - u| over the
  // candidates p it offers. A candidate's length is D(u) + |p - u| and rounding is monotone, so
  // the least candidate of u from any home is D(u) plus that least, computed once for all homes
  // (most vertices a read tests lie near o, and so are tested from every home). One object, one
  // thread: not thread-safe.
  class Band {
   public:
    Band(const VisibilityGraph& graph, const ObjectSet& standing, const GraspTarget& target);

   private:
    friend class ApproachTree;
    // The least |p - u| over u's candidates with |p - u| < `below` (infinity if none): what u
    // offers to a read that only takes candidates shorter than `below` from u.
    double leastOffer(int u, double below);
    struct Memo {
      double least, below;  // least over u's candidates shorter than `below`
    };
    const VisibilityGraph& graph_;
    const ObjectSet& standing_;
    const GraspTarget& target_;
    std::vector<int> near_;  // standing polygons near the band, nearest first
    std::vector<int> cut_;   // those that may cut a segment from the vertex being tested
    std::unordered_map<int, Memo> memo_;
  };

  // searchApproach(graph, target, standing, home).length for an object standing in `standing`
  // (band: Band(graph, standing, target), the same graph and set as the tree's); infinity when it
  // is unreachable. Const; thread-safe for distinct bands.
  double length(Band& band) const;

 private:
  // Reachable vertices bucketed in square cells, each cell with its least distance, so that
  // length() visits cells in order of a lower bound of their vertices' keys. A uniform grid
  // rather than an R-tree: the query is "cells by a bound", not a window.
  struct Cell {
    Vec2 lo{0, 0}, hi{0, 0};
    double least = 0;  // smallest distance of a vertex in the cell
    std::vector<int> vertices;
  };
  static constexpr double kCell = 2.0;  // m: a few objects of the paper's densest rooms per cell

  const VisibilityGraph& graph_;
  ObjectSet standing_;
  bool home_usable_ = false;
  std::vector<double> distance_;  // per vertex; infinity outside home's component
  std::vector<Cell> cells_;       // only cells holding a reachable vertex
};

}  // namespace mrcr
