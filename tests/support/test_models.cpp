#include "support/test_models.h"

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>

namespace flowfold::test {

std::string fetched_model(const std::string& relative) {
  const char* env = std::getenv("FLOWFOLD_TEST_MODELS");
  if (!env || !*env) return "";
  const std::string path = std::string(env) + "/" + relative;
  return std::filesystem::exists(path) ? path : "";
}

std::string fetched_model_or_skip(const std::string& relative) {
  std::string path = fetched_model(relative);
  if (path.empty()) MESSAGE("FLOWFOLD_TEST_MODELS unset or without " << relative << ": skipped");
  return path;
}

}  // namespace flowfold::test
