// bench_separation: what separated planning (MODEL.md "Robot-robot separation";
// engine/timing/SeparationBooking.hpp) costs, in two tables.
//  1. `--section paper`: planners on the bundled paper rooms, each solved with separation off and
//     on: mean planned (unseparated) makespan, mean separated makespan of the same sequence, the
//     added share, waits per plan, booking time per trip, and how many separated plans the
//     independent validator accepts.
//  2. `--section booking`: the booking alone at scale (the planners stop at n = 256): `--trips`
//     straight trips to random points of a large room, k robots each taking its next trip when
//     its previous one is home, booked in dispatch order; prints microseconds per booked trip.
//   bench_separation --section paper --planners greedy,dp --n 15,25 --k 2-5 --seeds 1-10
//   bench_separation --section booking --k 2,5,10,20 --trips 2000
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <random>

#include "engine/planner/Solve.hpp"
#include "engine/timing/SeparationBooking.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tools/bench/BenchArgs.hpp"
#include "tools/bench/BenchMain.hpp"
#include "tools/validate/Validator.hpp"

namespace mrcr::bench::bench_separation {

namespace {

using mrcr::bench::ints;
using mrcr::bench::split;

void paperSection(const std::string& planners, const std::string& kinds, const std::string& ns, const std::string& ks,
                  const std::string& seeds, double time_limit) {
  std::printf(
      "| planner | kind | n | k | rooms | planned makespan | separated makespan | added | waits/plan | booking us/trip "
      "| valid separated |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& planner : split(planners))
    for (const auto& kind : split(kinds))
      for (int n : ints(ns))
        for (int k : ints(ks)) {
          int rooms = 0, valid = 0;
          double planned = 0, separated = 0, waits = 0, us = 0;
          for (int seed : ints(seeds)) {
            const std::string file = std::string(MRCR_BENCH_SOURCE_DIR) + "/instances/paper/" + kind + "-n" +
                                     std::to_string(n) + "-s" + std::to_string(seed) + ".json";
            const mrcr::Instance in = mrcr::loadInstance(file);
            mrcr::SolveSettings st;
            st.planner = planner;
            st.request.robots = k;
            st.request.limits = {time_limit, 0, 1};
            st.t1_time_share = 0;
            st.separation = true;
            const mrcr::SolveOutcome out = mrcr::solveInstance(in, st);
            if (!out.plan.separated) continue;
            const auto& s = out.plan.stats["separation"];
            ++rooms;
            planned += s["unseparated_makespan"].get<double>();
            separated += out.plan.makespan;
            waits += s["waits"].get<double>();
            us += s["booking_us_per_trip"].get<double>();
            valid += mrcr::validatePlan(in, out.plan).valid();
          }
          if (rooms == 0) continue;
          std::printf("| %s | %s | %d | %d | %d | %.1f | %.1f | %+.1f%% | %.1f | %.1f | %d/%d |\n", planner.c_str(),
                      kind.c_str(), n, k, rooms, planned / rooms, separated / rooms, 100 * (separated / planned - 1),
                      waits / rooms, us / rooms, valid, rooms);
          std::fflush(stdout);
        }
}

// Straight trips home -> random point -> home in a `side` x `side` room with one home at the
// middle of the south wall; robots release in turn (the one whose previous trip ended first).
void bookingSection(const std::string& ks, int trips, double side) {
  std::printf("| k | trips | booked segments | us per booked trip | waits | fallbacks | makespan (s) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  mrcr::RobotSpec robot;  // r = 0.3, v = 1, pick = drop = 5
  for (int k : ints(ks)) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> x(1, side - 1), y(1.5, side - 1);
    mrcr::SeparationBooking booking(robot);
    std::vector<double> release(k, 0.0);
    const mrcr::Vec2 home(side / 2, robot.radius);
    double makespan = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < trips; ++i) {
      const int j = static_cast<int>(std::min_element(release.begin(), release.end()) - release.begin());
      const std::vector<mrcr::Vec2> path{home, {x(rng), y(rng)}};
      const mrcr::SeparatedTiming timing = booking.retime(path, {}, release[j]);
      mrcr::Trip trip;
      trip.robot = j;
      const mrcr::OutboundGeometry g = mrcr::outboundGeometry(path, timing.waits);
      mrcr::walkOut(g, timing.depart, robot.max_speed, timing.waits, [&](const mrcr::Vec2& p, double t) {
        trip.path.push_back({p, t});
      });
      trip.lift = timing.lift;
      const double home_t = mrcr::walkBack(g.points, timing.lift, robot.max_speed, [&](const mrcr::Vec2& p, double t) {
        trip.ret.push_back({p, t});
      });
      booking.book(trip);
      release[j] = home_t + robot.drop_time;  // exits of unbounded capacity: only the room is shared
      makespan = std::max(makespan, release[j]);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& s = booking.stats();
    std::printf("| %d | %d | %zu | %.1f | %d | %d | %.0f |\n", k, trips, booking.booked().size(), wall * 1e6 / trips,
                s.waits, s.fallbacks, makespan);
    std::fflush(stdout);
  }
}

}  // namespace

static int benchMain(int argc, char** argv) {
  CLI::App app{"Benchmark separated planning"};
  std::string section = "paper", planners = "greedy,dp", kinds = "cluttered,scattered", ns = "15,25", ks = "2-5",
              seeds = "1-10";
  int trips = 2000;
  double side = 60, time_limit = 60;
  app.add_option("--section", section, "paper | booking")->check(CLI::IsMember({"paper", "booking"}));
  app.add_option("--planners", planners, "paper: planners");
  app.add_option("--kinds", kinds, "paper: cluttered,scattered");
  app.add_option("--n", ns, "paper: object counts of instances/paper");
  app.add_option("--k", ks, "robot counts");
  app.add_option("--seeds", seeds, "paper: seeds 1-10");
  app.add_option("--time-limit", time_limit, "paper: seconds per solve");
  app.add_option("--trips", trips, "booking: trips booked");
  app.add_option("--side", side, "booking: side of the square room (m)");
  CLI11_PARSE(app, argc, argv);
  if (section == "paper")
    paperSection(planners, kinds, ns, ks, seeds, time_limit);
  else
    bookingSection(ks, trips, side);
  return 0;
}

}  // namespace mrcr::bench::bench_separation

MRCR_BENCH_PROGRAM(bench_separation, mrcr::bench::bench_separation::benchMain)
