#pragma once
/// A short name held inline (object kinds, colours, FSA state names), so messages
/// and perception carry text without allocating.

#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>

namespace cohort::runtime {

/// Up to `kMaxLength` characters; longer text is cut (and `truncated()` says so).
/// Compares case-insensitively, as MissionLab's languages do.
class Label {
 public:
  static constexpr std::size_t kMaxLength = 31;

  constexpr Label() = default;
  constexpr Label(std::string_view text) { assign(text); }  // NOLINT: implicit by design
  constexpr Label(const char* text) { assign(std::string_view(text)); }  // NOLINT: implicit by design

  constexpr void assign(std::string_view text) {
    truncated_ = text.size() > kMaxLength;
    size_ = static_cast<unsigned char>(std::min(text.size(), kMaxLength));
    for (std::size_t i = 0; i < size_; ++i) chars_[i] = text[i];
    for (std::size_t i = size_; i <= kMaxLength; ++i) chars_[i] = '\0';
  }
  constexpr std::string_view view() const { return {chars_.data(), size_}; }
  constexpr const char* c_str() const { return chars_.data(); }
  constexpr bool empty() const { return size_ == 0; }
  constexpr bool truncated() const { return truncated_; }

  /// Case-insensitive equality with any text.
  constexpr bool equals(std::string_view other) const {
    if (other.size() != size_) return false;
    for (std::size_t i = 0; i < size_; ++i)
      if (lower(chars_[i]) != lower(other[i])) return false;
    return true;
  }
  friend constexpr bool operator==(const Label& a, const Label& b) { return a.equals(b.view()); }

 private:
  static constexpr char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }
  std::array<char, kMaxLength + 1> chars_{};
  unsigned char size_ = 0;
  bool truncated_ = false;
};

}  // namespace cohort::runtime
