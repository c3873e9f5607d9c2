#include "operator_words.hpp"

#include "cohort/mlab/operator/diagnostic_kinds.hpp"

#include <algorithm>

namespace cohort::mlab::op {
namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

}  // namespace

bool split_words(std::string_view text, std::vector<Word>* words, std::size_t* end_column,
                 OperatorSyntaxError* error) {
  words->clear();
  *end_column = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    if (blank(text[i])) {
      ++i;
      continue;
    }
    if (text[i] == '#') break;
    Word w;
    w.column = static_cast<int>(i) + 1;
    if (text[i] == '"') {
      const std::size_t close = text.find('"', i + 1);
      if (close == std::string_view::npos) {
        if (error)
          *error = {kinds::unterminated_quote, w.column, "the quoted word has no closing '\"'"};
        return false;
      }
      w.text = std::string(text.substr(i + 1, close - i - 1));
      w.quoted = true;
      i = close + 1;
    } else {
      const std::size_t start = i;
      while (i < text.size() && !blank(text[i]) && text[i] != '#' && text[i] != '"') ++i;
      w.text = std::string(text.substr(start, i - start));
    }
    *end_column = i + 1;
    words->push_back(std::move(w));
  }
  if (words->empty()) {
    // Nothing but blanks (and a comment): a missing word goes after the blanks.
    std::size_t last = 0;
    for (std::size_t k = 0; k < text.size() && text[k] != '#'; ++k)
      if (!blank(text[k])) last = k + 1;
    *end_column = last + 1;
  }
  return true;
}

std::string written_word(std::string_view word) {
  const bool plain = !word.empty() && std::none_of(word.begin(), word.end(), [](char c) {
    return blank(c) || c == '#' || c == '"';
  });
  return plain ? std::string(word) : "\"" + std::string(word) + "\"";
}

}  // namespace cohort::mlab::op
