#pragma once
// The real models tests/fetch-test-models.sh downloads, found through the FLOWFOLD_TEST_MODELS environment
// variable; tests that need one skip (with a doctest MESSAGE) when it is absent.
#include <string>

namespace flowfold::test {

/// `relative` under FLOWFOLD_TEST_MODELS, or "" when that is unset or lacks the file.
std::string fetched_model(const std::string& relative);

}  // namespace flowfold::test
