#include "core/output_paths.h"

#include <filesystem>
#include <sys/stat.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace flowfold {

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ea, eb;
  const auto ca = std::filesystem::weakly_canonical(std::filesystem::absolute(a, ea), ea);
  const auto cb = std::filesystem::weakly_canonical(std::filesystem::absolute(b, eb), eb);
  return !ea && !eb && ca == cb;
}

void check_outputs(const std::vector<std::string>& inputs, const std::vector<NamedOutput>& outputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    const NamedOutput& o = outputs[i];
    if (o.path.empty()) continue;
    for (const std::string& in : inputs)
      if (!in.empty() && same_file(o.path, in))
        throw UsageError(o.option + " " + o.path + " is the input " + in + "; flowfold never replaces its input");
    for (size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && same_file(o.path, outputs[j].path))
        throw UsageError(o.option + " " + o.path + " is also the file of " + outputs[j].option +
                         "; give each output its own name");
  }
  for (const NamedOutput& o : outputs)
    if (!o.path.empty()) check_output_target(o.path);
}

}  // namespace flowfold
