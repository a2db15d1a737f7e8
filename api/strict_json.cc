#include "api/strict_json.h"

#include <cmath>
#include <iterator>
#include <optional>
#include <utility>
#include <vector>

#include "planning/detail/utf8.h"

namespace reachgraph::api {

namespace {

using Json = nlohmann::json;

// SAX events carry no position: this iterator records how far the lexer has read, so the
// handler can say where a duplicate member or an overflowing number is.
class TrackingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackingIterator(const char* position, const char** read_up_to)
      : position_(position), read_up_to_(read_up_to) {}

  reference operator*() const { return *position_; }
  TrackingIterator& operator++() {
    ++position_;
    *read_up_to_ = position_;
    return *this;
  }
  TrackingIterator operator++(int) {
    TrackingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const TrackingIterator& other) const { return position_ == other.position_; }
  bool operator!=(const TrackingIterator& other) const { return position_ != other.position_; }

 private:
  const char* position_;
  const char** read_up_to_;
};

// Builds the document from SAX events and enforces what the lexer does not. A SAX handler
// rather than parse()'s callback: with a callback, nlohmann rescans the parent container after
// every object it closes, which makes [{},{},...] quadratic (8 MiB of it takes hours).
class StrictBuilder {
 public:
  StrictBuilder(std::string_view text, const char* const* read_up_to)
      : text_(text), read_up_to_(read_up_to) {}

  Json& root() { return root_; }

  bool null() {
    put(nullptr);
    return true;
  }
  bool boolean(bool value) {
    put(value);
    return true;
  }
  bool number_integer(Json::number_integer_t value) {  // NOLINT(readability-identifier-naming)
    put(value);
    return true;
  }
  bool number_unsigned(Json::number_unsigned_t value) {  // NOLINT(readability-identifier-naming)
    put(value);
    return true;
  }
  bool number_float(Json::number_float_t value,  // NOLINT(readability-identifier-naming)
                    const Json::string_t& raw) {
    // nlohmann's parser refuses overflow itself (error 406, below); kept in case that changes.
    if (!std::isfinite(value)) {
      throw JsonSyntaxError(numberStart(raw), "the number " + raw + " overflows a double");
    }
    put(value);
    return true;
  }
  bool string(Json::string_t& value) {
    put(std::move(value));
    return true;
  }
  bool binary(Json::binary_t& /*value*/) {
    throw JsonSyntaxError(readSoFar(), "binary values are not JSON");
  }
  bool start_object(std::size_t /*size*/) {  // NOLINT(readability-identifier-naming)
    open(Json::object());
    return true;
  }
  bool key(Json::string_t& name) {
    Json& object = *open_.back();
    if (object.contains(name)) {
      throw JsonSyntaxError(keyStart(), "duplicate member name " + quoted(name));
    }
    member_ = &object[name];
    return true;
  }
  bool end_object() {  // NOLINT(readability-identifier-naming)
    open_.pop_back();
    return true;
  }
  bool start_array(std::size_t /*size*/) {  // NOLINT(readability-identifier-naming)
    open(Json::array());
    return true;
  }
  bool end_array() {  // NOLINT(readability-identifier-naming)
    open_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position,  // NOLINT(readability-identifier-naming)
                   const std::string& last_token, const Json::exception& error) {
    // 406: a number that overflows a double; say where the number starts.
    if (error.id == 406)
      throw JsonSyntaxError(numberStart(last_token), withoutPrefix(error.what()));
    // nlohmann's position counts the characters read; the offending one is the last of them.
    throw JsonSyntaxError(position > 0 ? position - 1 : 0, withoutPrefix(error.what()));
  }

 private:
  std::size_t readSoFar() const { return static_cast<std::size_t>(*read_up_to_ - text_.data()); }

  // The value goes into the innermost open container, or becomes the root. Pointers into open
  // containers stay valid: a container only grows after its open child has closed.
  Json* put(Json value) {
    if (open_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Json& parent = *open_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    *member_ = std::move(value);
    return member_;
  }

  void open(Json empty) {
    // Refused as the 65th level opens, before anything deeper is read.
    if (open_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
      throw JsonSyntaxError(readSoFar() > 0 ? readSoFar() - 1 : 0,
                            "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    open_.push_back(put(std::move(empty)));
  }

  // A member name's token has just been read up to its closing quote: its opening quote is the
  // nearest earlier quote not escaped by an odd run of backslashes.
  std::size_t keyStart() const {
    const std::size_t end = readSoFar();
    if (end < 2) return 0;
    for (std::size_t i = end - 1; i-- > 0;) {
      if (text_[i] != '"') continue;
      std::size_t backslashes = 0;
      while (backslashes < i && text_[i - 1 - backslashes] == '\\') ++backslashes;
      if (backslashes % 2 == 0) return i;
    }
    return 0;
  }

  // A number's token ends where the lexer stopped, or one byte before when it had to read the
  // byte after the number to see that the number had ended.
  std::size_t numberStart(const std::string& raw) const {
    const std::size_t end = readSoFar();
    if (end >= raw.size() + 1 && text_.compare(end - 1 - raw.size(), raw.size(), raw) == 0) {
      return end - 1 - raw.size();
    }
    return end >= raw.size() ? end - raw.size() : 0;
  }

  static std::string quoted(const std::string& name) {
    return Json(name).dump(-1, ' ', false, Json::error_handler_t::replace);
  }

  static std::string withoutPrefix(const std::string& message) {
    // "[json.exception.parse_error.101] parse error at line 1, column 2: ..." loses its tag.
    const std::size_t tag_end = message.find("] ");
    return tag_end == std::string::npos ? message : message.substr(tag_end + 2);
  }

  std::string_view text_;
  const char* const* read_up_to_;
  Json root_;
  std::vector<Json*> open_;
  Json* member_ = nullptr;
};

}  // namespace

JsonSyntaxError::JsonSyntaxError(std::size_t offset, const std::string& problem)
    : std::runtime_error("invalid JSON at byte " + std::to_string(offset) + ": " + problem),
      offset_(offset) {}

Json parseStrictJson(std::string_view text) {
  // nlohmann skips a byte-order mark silently; RFC 8259 says not to add one, so we refuse it.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    throw JsonSyntaxError(0, "a byte-order mark is not allowed");
  }
  // nlohmann's lexer takes a NUL byte for the end of input, so "{}\0junk" would pass; no
  // JSON text holds one (inside strings it must be escaped).
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    throw JsonSyntaxError(nul, "a NUL byte is not allowed");
  }
  // JSON outside strings is ASCII, so checking the whole text gives the exact offset.
  if (const auto bad = reachgraph::detail::firstInvalidUtf8(text)) {
    throw JsonSyntaxError(*bad, "invalid UTF-8");
  }
  const char* read_up_to = text.data();
  StrictBuilder builder(text, &read_up_to);
  const TrackingIterator first(text.data(), &read_up_to);
  const TrackingIterator last(text.data() + text.size(), &read_up_to);
  const bool parsed = Json::sax_parse(first, last, &builder, Json::input_format_t::json,
                                      /*strict=*/true, /*ignore_comments=*/false);
  if (!parsed) throw JsonSyntaxError(text.size(), "unexpected end of the parse");
  return std::move(builder.root());
}

}  // namespace reachgraph::api
