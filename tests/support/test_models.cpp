#include "support/test_models.h"

#include <cstdlib>
#include <filesystem>

namespace flowfold::test {

std::string fetched_model(const std::string& relative) {
  const char* env = std::getenv("FLOWFOLD_TEST_MODELS");
  if (!env || !*env) return "";
  const std::string path = std::string(env) + "/" + relative;
  return std::filesystem::exists(path) ? path : "";
}

}  // namespace flowfold::test
