#include "cli/suggest.h"

#include <algorithm>

namespace flowfold::cli {

int edit_distance(const std::string& a, const std::string& b) {
  // Optimal string alignment: Levenshtein plus the swap of two neighbours, the commonest typo.
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string closest_word(const std::string& word, const std::vector<std::string>& candidates) {
  // Leading dashes are not letters a person mistypes: compare what follows them.
  auto bare = [](const std::string& s) { return s.substr(std::min(s.find_first_not_of('-'), s.size())); };
  const std::string w = bare(word);
  const int allowed = w.size() >= 9 ? 3 : w.size() >= 5 ? 2 : 1;
  std::string best;
  int best_d = allowed + 1;
  for (const std::string& c : candidates) {
    const int dist = edit_distance(w, bare(c));
    if (dist < best_d) best_d = dist, best = c;
  }
  return best;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string c = closest_word(word, candidates);
  return c.empty() ? "" : "; did you mean '" + c + "'?";
}

}  // namespace flowfold::cli
