#pragma once
// Design candidates from the physical solutions of one synthesis, the paper's way (§8): one member of each
// redundant pair (the relabelling sigma: D <-> F, G <-> H) removed, and the cognates the synthesis did not
// return added, so that every cognate triple is listed once, whole (docs/candidates.md).
#include <cstddef>
#include <string>
#include <vector>

#include "mechanism/linkage.h"

namespace sixbar::candidates {

enum class CandidateSource {
  synthesized,  // returned by the synthesis (in one of its two labellings)
  cognate,      // a Roberts-Chebyshev cognate of a synthesized linkage that the synthesis missed
};

const char* source_name(CandidateSource source);

struct Candidate {
  mechanism::Linkage linkage;
  CandidateSource source = CandidateSource::synthesized;
  std::size_t triple = 0;  // its cognate triple: candidates 3 t, 3 t + 1, 3 t + 2
  int member = 0;          // 0, 1, 2: the linkage, kappa1 and kappa2 of the triple's first solution
};

struct CandidateOptions {
  double tolerance = 1e-6;  // relative: two solutions closer than this are the same linkage
  std::string validate() const;
};

struct CandidateSet {
  std::vector<Candidate> candidates;  // in triples, 3 consecutive entries each
  std::size_t linkage_solutions = 0;  // physical solutions given (each labelling counted)
  std::size_t redundant_removed = 0;  // solutions that repeated a geometry already listed
  std::size_t cognates_added = 0;     // candidates with source cognate
  std::size_t triples() const { return candidates.size() / 3; }
};

CandidateSet design_candidates(const std::vector<mechanism::Linkage>& solutions, const CandidateOptions& options = {});

}  // namespace sixbar::candidates
