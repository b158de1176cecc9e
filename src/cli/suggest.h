#pragma once
// "Did you mean ...?" for a mistyped option, command or value: the closest known word by edit distance.
#include <string>
#include <vector>

namespace flowfold::cli {

/// Levenshtein distance (insertions, deletions, substitutions; a swap of neighbours counts 1).
int edit_distance(const std::string& a, const std::string& b);

/// The candidate closest to `word` when it is close enough to be a typo (at most 1 edit for short words,
/// 2 from 5 characters, 3 from 9), else "". Ties go to the first candidate.
std::string closest_word(const std::string& word, const std::vector<std::string>& candidates);

/// "; did you mean 'X'?" for the closest candidate, or "" when none is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace flowfold::cli
