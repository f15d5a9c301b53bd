// Fortran list-directed input (READ(unit,*)): the tokenizer behind the thesis's .inp reader.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tl::model {

// Reads a text the way a sequence of Fortran `READ(u,*) a, b, c` statements does: each read
// starts on a new line, takes its values (separated by blanks and/or one comma) across as many
// lines as it needs, and ignores the rest of its last line. A value may carry a repeat count
// (3*0.0). Errors are tl::InputError naming the file, the line and the field.
class ListDirectedReader {
 public:
  ListDirectedReader(std::string_view text, std::string file_name);

  // Starts the next READ statement: moves to the line after the last one read.
  void next_record();
  int read_int(const std::string& field);
  double read_real(const std::string& field);  // Fortran forms (1., .5, 1E3, 1D3); no NaN/inf
  std::string read_line();                     // a whole line (the header); starts a record

  int line() const { return line_; }  // 1-based line of the last value read
  const std::string& file_name() const { return file_; }
  bool at_end() const;  // nothing but blanks left

  // Numbers (not words) left after the last value read, on its line and on all later lines:
  // Fortran would ignore them, but they usually mean that a count in the file is wrong.
  struct Leftover {
    int count = 0;
    int first_line = 0;
  };
  Leftover numbers_left() const;
  // Numbers left unread on the line of the last value read, up to the first word (a comment
  // after the values is common; more numbers before it usually mean a decimal comma, "12,4",
  // which Fortran reads as two values).
  int numbers_left_on_line() const;

 private:
  struct Token {
    std::string text;
    int line;
  };
  Token next_token(const std::string& field);
  bool fetch_line();

  std::vector<std::string_view> lines_;
  std::string file_;
  std::size_t next_line_ = 0;  // index of the next line to fetch
  std::string_view rest_;      // unread part of the current line
  bool have_line_ = false;
  int line_ = 0;
  std::string repeat_value_;
  int repeat_left_ = 0;
  int repeat_line_ = 0;
};

}  // namespace tl::model
