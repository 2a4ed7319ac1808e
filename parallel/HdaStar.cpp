// hdaStar (see HdaStar.hpp): the entry point; the search is parallel/HdaSearch.hpp.
#include "parallel/HdaStar.hpp"

#include <algorithm>

#include "parallel/HdaSearch.hpp"

namespace mrcr {

SearchOutcome hdaStar(const DecisionSuccessors& successors, const StateCodec& codec, const SearchHeuristic& heuristic,
                      const DecisionState& root, const SearchSettings& settings, const Termination& termination) {
  SearchSettings s = settings;
  s.threads = std::max(1, s.threads);
  s.batchStates = std::max<std::size_t>(1, s.batchStates);
  hda::Search search(successors, codec, heuristic, s, termination);
  return search.run(root);
}

}  // namespace mrcr
