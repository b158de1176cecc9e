#include "cli_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace flowfold::test {

CommandResult run_command(const std::string& command, Stderr stderr_mode) {
  const std::string full = command + (stderr_mode == Stderr::kKeep ? " 2>&1" : " 2>/dev/null");
  CommandResult r;
  FILE* p = popen(full.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

CommandResult run_flowfold(const std::string& args, Stderr stderr_mode) {
  return run_command(std::string(FLOWFOLD_BINARY) + " " + args, stderr_mode);
}

std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("flowfold-test-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string example(const std::string& name) { return std::string(FLOWFOLD_SOURCE_DIR) + "/examples/" + name; }

int pdf_pages(const std::filesystem::path& pdf) {
  const CommandResult info = run_command("pdfinfo " + pdf.string());
  const auto at = info.out.find("Pages:");
  return at == std::string::npos ? -1 : std::stoi(info.out.substr(at + 6));
}

}  // namespace flowfold::test
