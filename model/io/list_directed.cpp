// Fortran list-directed reading: records, value separators, repeat counts, Fortran real forms.
#include "model/io/list_directed.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "common/error.hpp"

namespace tl::model {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string quoted(std::string_view s) {
  std::string out = "'";
  for (char c : s.substr(0, 40)) out += (static_cast<unsigned char>(c) < 32 || c == 127) ? '?' : c;
  if (s.size() > 40) out += "...";
  return out + "'";
}

// Fortran real: [+-] (digits [. [digits]] | . digits) [(E|D) [+-] digits].
bool is_fortran_real(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E' || s[i] == 'd' || s[i] == 'D')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exp = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++exp;
    if (exp == 0) return false;
  }
  return i == s.size();
}

bool looks_like_nan_or_inf(std::string_view s) {
  std::string low;
  for (char c : s) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!low.empty() && (low[0] == '+' || low[0] == '-')) low.erase(0, 1);
  return low.rfind("nan", 0) == 0 || low.rfind("inf", 0) == 0;
}

}  // namespace

ListDirectedReader::ListDirectedReader(std::string_view text, std::string file_name)
    : file_(std::move(file_name)) {
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      if (start < text.size()) lines_.push_back(text.substr(start));
      break;
    }
    lines_.push_back(text.substr(start, end - start));
    start = end + 1;
  }
}

bool ListDirectedReader::fetch_line() {
  if (next_line_ >= lines_.size()) return false;
  rest_ = lines_[next_line_];
  line_ = static_cast<int>(++next_line_);
  have_line_ = true;
  return true;
}

void ListDirectedReader::next_record() {
  // The previous READ consumed its last line; any values left on it are ignored, as Fortran does.
  have_line_ = false;
  rest_ = {};
  repeat_left_ = 0;
}

std::string ListDirectedReader::read_line() {
  next_record();
  if (!fetch_line()) throw InputError(file_, 0, "header", "the file is empty");
  have_line_ = false;
  return std::string(rest_);
}

bool ListDirectedReader::at_end() const {
  auto blank = [](std::string_view s) {
    for (char c : s) {
      if (!is_blank(c)) return false;
    }
    return true;
  };
  if (have_line_ && !blank(rest_)) return false;
  for (std::size_t i = next_line_; i < lines_.size(); ++i) {
    if (!blank(lines_[i])) return false;
  }
  return true;
}

ListDirectedReader::Leftover ListDirectedReader::numbers_left() const {
  Leftover out;
  auto scan = [&](std::string_view s, int line) {
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (is_blank(s[i]) || s[i] == ',')) ++i;
      std::size_t n = i;
      while (n < s.size() && !is_blank(s[n]) && s[n] != ',') ++n;
      if (n > i && is_fortran_real(s.substr(i, n - i))) {
        if (out.count++ == 0) out.first_line = line;
      }
      i = n;
    }
  };
  if (have_line_) scan(rest_, line_);
  out.count += repeat_left_;
  if (repeat_left_ > 0 && out.first_line == 0) out.first_line = repeat_line_;
  for (std::size_t i = next_line_; i < lines_.size(); ++i) scan(lines_[i], static_cast<int>(i) + 1);
  return out;
}

int ListDirectedReader::numbers_left_on_line() const {
  int count = repeat_left_;
  if (!have_line_) return count;
  std::size_t i = 0;
  const std::string_view s = rest_;
  while (i < s.size()) {
    while (i < s.size() && (is_blank(s[i]) || s[i] == ',')) ++i;
    std::size_t n = i;
    while (n < s.size() && !is_blank(s[n]) && s[n] != ',') ++n;
    if (n == i || !is_fortran_real(s.substr(i, n - i))) break;
    ++count;
    i = n;
  }
  return count;
}

ListDirectedReader::Token ListDirectedReader::next_token(const std::string& field) {
  if (repeat_left_ > 0) {
    --repeat_left_;
    return {repeat_value_, repeat_line_};
  }
  for (;;) {
    if (!have_line_ && !fetch_line()) {
      throw InputError(file_, line_, field,
                       "too few numbers: the file ends where " + field + " should be");
    }
    std::size_t i = 0;
    while (i < rest_.size() && is_blank(rest_[i])) ++i;
    rest_.remove_prefix(i);
    if (rest_.empty()) {
      have_line_ = false;  // a value list continues on the next line
      continue;
    }
    if (rest_.front() == ',') {
      throw InputError(file_, line_, field,
                       "empty value (two commas, or a comma where a number should be): every "
                       "value must be given");
    }
    if (rest_.front() == '/') {
      throw InputError(file_, line_, field,
                       "a '/' ends the list before " + field + ": too few numbers");
    }
    std::size_t n = 0;
    while (n < rest_.size() && !is_blank(rest_[n]) && rest_[n] != ',' && rest_[n] != '/') ++n;
    Token tok{std::string(rest_.substr(0, n)), line_};
    rest_.remove_prefix(n);
    // The separator: blanks, then at most one comma.
    std::size_t j = 0;
    while (j < rest_.size() && is_blank(rest_[j])) ++j;
    if (j < rest_.size() && rest_[j] == ',') ++j;
    rest_.remove_prefix(j);

    // A repeat count r*c stands for r copies of c.
    const std::size_t star = tok.text.find('*');
    if (star != std::string::npos) {
      int count = 0;
      const auto* b = tok.text.data();
      const auto [p, ec] = std::from_chars(b, b + star, count);
      if (ec != std::errc() || p != b + star || count < 1 || star + 1 >= tok.text.size()) {
        throw InputError(file_, line_, field,
                         "expected a number, found " + quoted(tok.text) +
                             " (a repeat count is written like 3*0.0)");
      }
      if (count > 1'000'000) {
        throw InputError(file_, line_, field,
                         "repeat count " + std::to_string(count) + " is too large");
      }
      repeat_value_ = tok.text.substr(star + 1);
      repeat_left_ = count - 1;
      repeat_line_ = line_;
      tok.text = repeat_value_;
    }
    return tok;
  }
}

int ListDirectedReader::read_int(const std::string& field) {
  const Token tok = next_token(field);
  std::string_view s = tok.text;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  long long value = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range ||
      (ec == std::errc() && p == s.data() + s.size() &&
       (value > std::numeric_limits<int>::max() || value < std::numeric_limits<int>::min()))) {
    throw InputError(file_, tok.line, field, "integer " + quoted(tok.text) + " is out of range");
  }
  if (ec != std::errc() || p != s.data() + s.size() || s.empty()) {
    throw InputError(file_, tok.line, field, "expected an integer, found " + quoted(tok.text));
  }
  return static_cast<int>(value);
}

double ListDirectedReader::read_real(const std::string& field) {
  const Token tok = next_token(field);
  if (looks_like_nan_or_inf(tok.text)) {
    throw InputError(file_, tok.line, field,
                     "expected a finite number, found " + quoted(tok.text) +
                         " (NaN and infinity are not accepted)");
  }
  if (!is_fortran_real(tok.text)) {
    throw InputError(file_, tok.line, field, "expected a number, found " + quoted(tok.text));
  }
  std::string c = tok.text;
  for (char& ch : c) {
    if (ch == 'd' || ch == 'D') ch = 'e';  // Fortran double-precision exponent
  }
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(c.c_str(), &end);
  if (!std::isfinite(value) || errno == ERANGE) {
    if (std::isfinite(value) && std::abs(value) < 1.0) return 0.0;  // underflow: as good as 0
    throw InputError(file_, tok.line, field, "number " + quoted(tok.text) + " is out of range");
  }
  line_ = tok.line;
  return value;
}

}  // namespace tl::model
