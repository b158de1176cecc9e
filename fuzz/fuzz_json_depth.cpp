// libFuzzer entry for the JSON depth scan (core/json_depth.h) that guards every parser of untrusted JSON:
// whatever the bytes, a text the scan passes must parse (or be refused) by nlohmann::json without
// overflowing the stack, and the scan must never pass a text nested deeper than it says (the parser's own
// count: a SAX parse's deepest start_array/start_object, on texts that are valid JSON).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/json_depth.h"

namespace {

// Counts the deepest nesting the parser itself sees.
struct DepthSax : nlohmann::json_sax<nlohmann::json> {
  int depth = 0, deepest = 0;
  bool start() {
    deepest = std::max(deepest, ++depth);
    return true;
  }
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return start(); }
  bool key(string_t&) override { return true; }
  bool end_object() override { return --depth, true; }
  bool start_array(std::size_t) override { return start(); }
  bool end_array() override { return --depth, true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const int limit = 16;  // small, so the fuzzer reaches both sides of it
  const size_t at = flowfold::json_too_deep_at(text, limit);
  DepthSax sax;
  const bool valid = nlohmann::json::sax_parse(text.begin(), text.end(), &sax, nlohmann::json::input_format_t::json, true);
  // The dangerous direction only: the scan may refuse more (it reads past a NUL byte, where nlohmann stops).
  if (valid && sax.deepest > limit && at == std::string_view::npos) std::abort();
  if (at == std::string_view::npos) {
    nlohmann::json j = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
    if (!j.is_discarded()) (void)j.dump();  // dump recurses too
  }
  return 0;
}
