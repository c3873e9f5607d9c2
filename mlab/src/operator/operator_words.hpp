#pragma once
// The words of an operator action or script line: blank-separated, a double-quoted
// word may hold blanks, `#` starts a comment to the end of the text.

#include "cohort/mlab/operator/operator_action.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cohort::mlab::op {

struct Word {
  std::string text;     // without the quotes
  int column = 1;       // 1-based, of its first character (the quote when quoted)
  bool quoted = false;  // a quoted word is never a keyword or a number
};

// Splits `text` into words, up to a `#` outside quotes. `end_column` is the column just
// after the last word (where a missing word would be reported). False, with an
// unterminated_quote error, for a quote without its closing quote.
bool split_words(std::string_view text, std::vector<Word>* words, std::size_t* end_column, OperatorSyntaxError* error);

// A trait or key as an action writes it: quoted when it would not read back as one word.
std::string written_word(std::string_view word);

}  // namespace cohort::mlab::op
