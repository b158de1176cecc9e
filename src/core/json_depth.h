#pragma once
// A JSON nesting-depth check over the raw bytes, run before any JSON parser sees untrusted text: the parsers
// we use recurse per nesting level (parse, dump, destruction), so a file nested tens of thousands deep
// would overflow the stack.
#include <cstddef>
#include <string_view>

namespace flowfold {

/// Deepest nesting of arrays and objects glTF files (and our own JSON) ever need; deeper is refused.
constexpr int kMaxJsonDepth = 128;

/// The byte offset where `text` first nests deeper than `max_depth` arrays/objects, or npos when it never
/// does. Brackets inside strings (with escapes) are not counted. Malformed JSON is left to the parser.
size_t json_too_deep_at(std::string_view text, int max_depth = kMaxJsonDepth);

}  // namespace flowfold
