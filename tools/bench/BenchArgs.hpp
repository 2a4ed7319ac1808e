// List arguments of the bench programs: "a,b,c" and integer ranges "1-5,8".
#pragma once
#include <sstream>
#include <string>
#include <vector>

namespace mrcr::bench {

inline std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

inline std::vector<int> ints(const std::string& s) {
  std::vector<int> out;
  for (const auto& item : split(s)) {
    const auto dash = item.find('-');
    if (dash == std::string::npos) {
      out.push_back(std::stoi(item));
      continue;
    }
    for (int i = std::stoi(item.substr(0, dash)); i <= std::stoi(item.substr(dash + 1)); ++i) out.push_back(i);
  }
  return out;
}

}  // namespace mrcr::bench
