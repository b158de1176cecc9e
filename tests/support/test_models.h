#pragma once
// The real models tests/fetch-test-models.sh downloads, found through the FLOWFOLD_TEST_MODELS environment
// variable; tests that need one skip (with a doctest MESSAGE) when it is absent.
#include <string>

namespace flowfold::test {

/// `relative` under FLOWFOLD_TEST_MODELS, or "" when that is unset or lacks the file.
std::string fetched_model(const std::string& relative);

/// fetched_model, with a doctest MESSAGE naming the file when it is missing (the case then skips itself:
/// `if (path.empty()) return;`).
std::string fetched_model_or_skip(const std::string& relative);

}  // namespace flowfold::test
