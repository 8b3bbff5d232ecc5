// Locale-independent scanning of whitespace-separated tokens, shared by the ASCII formats.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace mnk::io {

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Splits a buffer into lines (\n, \r\n or a lone \r) and tracks the 1-based line number.
class LineReader {
 public:
  explicit LineReader(std::string_view bytes) : rest_(bytes), size_(bytes.size()) {}
  bool next(std::string_view& line) {
    if (rest_.empty()) return false;
    std::size_t end = 0;
    while (end < rest_.size() && rest_[end] != '\n' && rest_[end] != '\r') ++end;
    line = rest_.substr(0, end);
    std::size_t skip = end;
    if (skip < rest_.size()) {
      if (rest_[skip] == '\r' && skip + 1 < rest_.size() && rest_[skip + 1] == '\n') ++skip;
      ++skip;
    }
    rest_.remove_prefix(skip);
    ++line_number_;
    return true;
  }
  std::size_t line_number() const { return line_number_; }
  // Bytes consumed so far: where the next line starts.
  std::size_t offset() const { return size_ - rest_.size(); }

 private:
  std::string_view rest_;
  std::size_t size_;
  std::size_t line_number_ = 0;
};

// Whitespace-separated tokens of a buffer regardless of line breaks, for formats whose values may
// wrap lines (PLY ASCII bodies, ASCII STL). line() is the 1-based line of the last token.
class TokenReader {
 public:
  explicit TokenReader(std::string_view bytes, std::size_t first_line = 1) : rest_(bytes), line_(first_line) {}
  // The next token, or an empty view at the end of the buffer.
  std::string_view next() {
    skip_blank();
    std::size_t e = 0;
    while (e < rest_.size() && !is_space(rest_[e]) && rest_[e] != '\n') ++e;
    const std::string_view token = rest_.substr(0, e);
    rest_.remove_prefix(e);
    return token;
  }
  // Drops what is left of the current line (e.g. a name after "solid").
  void skip_line() {
    while (!rest_.empty() && rest_.front() != '\n' && rest_.front() != '\r') rest_.remove_prefix(1);
  }
  // True when only whitespace is left.
  bool at_end() {
    skip_blank();
    return rest_.empty();
  }
  std::size_t line() const { return line_; }

 private:
  void skip_blank() {
    while (!rest_.empty()) {
      const char c = rest_.front();
      if (c == '\n' || (c == '\r' && (rest_.size() == 1 || rest_[1] != '\n'))) ++line_;
      else if (!is_space(c)) break;
      rest_.remove_prefix(1);
    }
  }
  std::string_view rest_;
  std::size_t line_;
};

// Takes the next whitespace-separated token from `s` (empty when none is left).
inline std::string_view next_token(std::string_view& s) {
  std::size_t b = 0;
  while (b < s.size() && is_space(s[b])) ++b;
  std::size_t e = b;
  while (e < s.size() && !is_space(s[e])) ++e;
  std::string_view token = s.substr(b, e - b);
  s.remove_prefix(e);
  return token;
}

// Whole-token number parsing; false when the token is not entirely a number.
inline bool parse_double(std::string_view t, double& out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && p == t.data() + t.size();
}

inline bool parse_int64(std::string_view t, int64_t& out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && p == t.data() + t.size();
}

// The shortest text that reads back to the same double (exact round trip).
std::string format_double(double v);

}  // namespace mnk::io
