// `mrcr stats INSTANCE|FOLDER... [--json]`: per room n, the blocked share at the start, the depth
// of the longest blocking chain and the mean and sd of the single-trip cost 2 d(o, S) / v + pick +
// drop (RoomStats.hpp; MODEL.md "Reachable"), and over all rooms given each column's mean, sd and
// coefficient of variation: whether a benchmark's rooms differ enough to tell planners apart
// (paper Sec. VI). A folder stands for its *.json files, in name order.
//
// --json prints exactly one line:
//   {"rooms": [{"file": F, "name": N, "objects": n, "blocked_share": x, "chain_depth": d,
//               "trip_mean": s, "trip_sd": s}, ...],
//    "summary": {"objects": {"mean": m, "sd": s, "cv": c}, "blocked_share": {...}, ...}}
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/model/InputError.hpp"
#include "instances/generator/RoomStats.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tools/cli/Command.hpp"

namespace {

namespace fs = std::filesystem;

struct StatsArgs {
  std::vector<std::string> inputs;
  bool json = false;
};

std::vector<std::string> expandInputs(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& input : inputs) {
    std::error_code error;
    if (!fs::is_directory(input, error)) {
      files.push_back(input);
      continue;
    }
    std::vector<std::string> inFolder;
    for (const fs::directory_entry& e : fs::directory_iterator(input))
      if (e.is_regular_file() && e.path().extension() == ".json") inFolder.push_back(e.path().string());
    if (inFolder.empty()) throw mrcr::InputError(input + ": no *.json instance files in this folder");
    std::sort(inFolder.begin(), inFolder.end());
    files.insert(files.end(), inFolder.begin(), inFolder.end());
  }
  return files;
}

struct Column {
  const char* key;
  double (*get)(const mrcr::RoomStats&);
};

const std::vector<Column>& columns() {
  static const std::vector<Column> all = {
      {"objects", [](const mrcr::RoomStats& s) { return static_cast<double>(s.objects); }},
      {"blocked_share", [](const mrcr::RoomStats& s) { return s.blocked_share; }},
      {"chain_depth", [](const mrcr::RoomStats& s) { return static_cast<double>(s.chain_depth); }},
      {"trip_mean", [](const mrcr::RoomStats& s) { return s.trip_mean; }},
      {"trip_sd", [](const mrcr::RoomStats& s) { return s.trip_sd; }},
  };
  return all;
}

std::vector<mrcr::Spread> summarise(const std::vector<mrcr::RoomStats>& rooms) {
  std::vector<mrcr::Spread> out;
  for (const Column& c : columns()) {
    std::vector<double> values;
    values.reserve(rooms.size());
    for (const mrcr::RoomStats& r : rooms) values.push_back(c.get(r));
    out.push_back(mrcr::spreadOf(values));
  }
  return out;
}

void printJson(const std::vector<std::string>& files, const std::vector<mrcr::RoomStats>& rooms) {
  nlohmann::ordered_json j;
  j["rooms"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const mrcr::RoomStats& r = rooms[i];
    j["rooms"].push_back({{"file", files[i]},
                          {"name", r.name},
                          {"objects", r.objects},
                          {"blocked_share", r.blocked_share},
                          {"chain_depth", r.chain_depth},
                          {"trip_mean", r.trip_mean},
                          {"trip_sd", r.trip_sd}});
  }
  const std::vector<mrcr::Spread> spread = summarise(rooms);
  nlohmann::ordered_json summary;
  for (std::size_t c = 0; c < columns().size(); ++c)
    summary[columns()[c].key] = {{"mean", spread[c].mean}, {"sd", spread[c].sd}, {"cv", spread[c].cv}};
  j["summary"] = summary;
  std::printf("%s\n", j.dump().c_str());
}

void printTable(const std::vector<mrcr::RoomStats>& rooms) {
  std::printf("%-28s %4s %8s %6s %10s %9s\n", "room", "n", "blocked", "chain", "trip mean", "trip sd");
  for (const mrcr::RoomStats& r : rooms)
    std::printf("%-28s %4d %7.1f%% %6d %9.2fs %8.2fs\n", r.name.c_str(), r.objects, 100 * r.blocked_share,
                r.chain_depth, r.trip_mean, r.trip_sd);
  if (rooms.size() < 2) return;
  const std::vector<mrcr::Spread> s = summarise(rooms);
  std::printf("%-28s %4.1f %7.1f%% %6.2f %9.2fs %8.2fs\n", "mean", s[0].mean, 100 * s[1].mean, s[2].mean, s[3].mean,
              s[4].mean);
  std::printf("%-28s %4.1f %7.1f%% %6.2f %9.2fs %8.2fs\n", "sd", s[0].sd, 100 * s[1].sd, s[2].sd, s[3].sd, s[4].sd);
  std::printf("%-28s %4.2f %8.2f %6.2f %10.3f %9.3f\n", "cv (sd / mean)", s[0].cv, s[1].cv, s[2].cv, s[3].cv, s[4].cv);
}

int runStats(const StatsArgs& a) {
  const std::vector<std::string> files = expandInputs(a.inputs);
  // Every file is loaded before anything is printed: a bad one stops the command with its name
  // and no partial table.
  std::vector<mrcr::Instance> instances;
  instances.reserve(files.size());
  for (const std::string& f : files) instances.push_back(mrcr::loadInstance(f));
  std::vector<mrcr::RoomStats> rooms;
  rooms.reserve(instances.size());
  for (const mrcr::Instance& in : instances) rooms.push_back(mrcr::measureRoom(in));
  if (a.json)
    printJson(files, rooms);
  else
    printTable(rooms);
  return 0;
}

mrcr::cli::RegisterCommand statsCommand{
    "stats", "Per room: blocked share, longest blocking chain, single-trip cost; spread over rooms", [](CLI::App& sub) {
      auto a = std::make_shared<StatsArgs>();
      sub.add_option("instances", a->inputs, "instance files (mrcr-instance/1) or folders of them")->required();
      sub.add_flag("--json", a->json, "print one line {\"rooms\": [...], \"summary\": {...}}");
      return [a] { return runStats(*a); };
    }};

}  // namespace
